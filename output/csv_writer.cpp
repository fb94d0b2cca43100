#include "output/csv_writer.h"

#include <stdio_ext.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>

namespace rocketsim::output {

namespace {
// Characters of one formatted value and its separator (24 at most for a double).
constexpr std::size_t kMaxChars = 32;
}  // namespace

CsvWriter::CsvWriter(const std::string& path, const std::vector<std::string>& columns,
                     std::size_t rows_per_block, const std::string& comment)
    : n_(columns.size()), rows_per_block_(std::max<std::size_t>(rows_per_block, 1)), path_(path) {
  f_ = std::fopen(path.c_str(), "w+");  // readable too: a failure cuts it back to its last row
  if (f_ == nullptr) throw OutputError("cannot write '" + path + "': " + std::strerror(errno));
  std::setvbuf(f_, nullptr, _IOFBF, 1 << 16);
  if (!comment.empty()) {
    std::fputs("# ", f_);
    std::fputs(comment.c_str(), f_);
    std::fputc('\n', f_);
  }
  for (std::size_t i = 0; i < n_; ++i) {
    std::fputs(columns[i].c_str(), f_);
    std::fputc(i + 1 < n_ ? ',' : '\n', f_);
  }
  // Both blocks at full size from the start: no allocation per row afterwards.
  filling_.reserve(rows_per_block_ * n_);
  pending_.reserve(rows_per_block_ * n_);
  text_.resize(std::max<std::size_t>(n_, 1) * kMaxChars);
}

CsvWriter::~CsvWriter() {
  try {
    Flush();
  } catch (const OutputError&) {  // NOLINT(bugprone-empty-catch): reported by Flush() callers
  }
  if (thread_.joinable()) {
    {
      const std::lock_guard<std::mutex> lock(mu_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }
  if (f_ != nullptr) std::fclose(f_);
}

void CsvWriter::Row(const double* values) {
  // A failed write stops the caller at its next row, not only at the next block or Flush().
  if (failed_.load(std::memory_order_relaxed)) ThrowIfFailed();
  if (n_ == 0) return;
  filling_.insert(filling_.end(), values, values + n_);
  if (filling_.size() >= rows_per_block_ * n_) Submit();
}

void CsvWriter::Submit() {
  std::unique_lock<std::mutex> lock(mu_);
  WaitIdle(lock);
  if (!error_.empty()) {
    lock.unlock();
    ThrowIfFailed();
  }
  pending_.swap(filling_);
  filling_.clear();
  has_pending_ = true;
  if (!thread_.joinable()) thread_ = std::thread(&CsvWriter::Worker, this);
  lock.unlock();
  cv_.notify_all();
}

void CsvWriter::WaitIdle(std::unique_lock<std::mutex>& lock) {
  cv_.wait(lock, [this] { return !has_pending_; });
}

void CsvWriter::Worker() {
  // Below the flight's priority: on a machine with no spare core, formatting yields to the
  // simulation instead of competing with it (Linux: the nice value is per thread).
  setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), 10);
  std::unique_lock<std::mutex> lock(mu_);
  for (;;) {
    cv_.wait(lock, [this] { return has_pending_ || stop_; });
    if (!has_pending_) return;  // stopping, nothing left
    lock.unlock();
    Write(pending_);  // pending_ is not touched by the caller while has_pending_
    lock.lock();
    has_pending_ = false;
    cv_.notify_all();
  }
}

void CsvWriter::Write(const std::vector<double>& block) {
  // Shortest representation that reads back to the same double (std::to_chars without a
  // precision): lossless, locale-independent, and several times faster than printf.
  // Integral values below 2^53 (flags, counts, sensor numbers, exact zeros) take the
  // integer conversion, which is faster still and prints 100000 where the shortest form
  // would be 1e+05.
  constexpr double kExactInteger = 9007199254740992.0;  // 2^53
  const std::size_t rows = n_ == 0 ? 0 : block.size() / n_;
  if (failed_.load()) return;  // nothing after a gap
  bool ok = true;
  for (std::size_t r = 0; r < rows && ok; ++r) {
    char* p = text_.data();
    char* const end = text_.data() + text_.size();
    const double* values = block.data() + r * n_;
    for (std::size_t i = 0; i < n_; ++i) {
      const double v = values[i];
      if (std::abs(v) < kExactInteger && v == std::trunc(v) && !(v == 0.0 && std::signbit(v))) {
        p = std::to_chars(p, end, static_cast<long long>(v)).ptr;
      } else {
        p = std::to_chars(p, end, v).ptr;
      }
      *p++ = ',';
    }
    p[-1] = '\n';
    const auto len = static_cast<std::size_t>(p - text_.data());
    ok = ok && std::fwrite(text_.data(), 1, len, f_) == len;
  }
  if (!ok) Fail(std::strerror(errno));
}

void CsvWriter::Fail(const std::string& why) {
  const std::lock_guard<std::mutex> lock(mu_);
  if (error_.empty()) error_ = "write to '" + path_ + "' failed: " + why;
  failed_ = true;
}

void CsvWriter::ThrowIfFailed() {
  std::string e;
  {
    const std::lock_guard<std::mutex> lock(mu_);
    e = error_;
  }
  if (!e.empty()) throw OutputError(e);
}

void CsvWriter::Flush() {
  {
    std::unique_lock<std::mutex> lock(mu_);
    WaitIdle(lock);
  }
  // The writer thread is idle: the caller formats the rest itself.
  if (!filling_.empty()) {
    Write(filling_);
    filling_.clear();
  }
  if (!failed_.load() && std::fflush(f_) != 0) Fail(std::strerror(errno));
  if (failed_.load()) {
    TrimToWholeRows();
    ThrowIfFailed();
  }
}

void CsvWriter::TrimToWholeRows() {
  if (trimmed_) return;
  trimmed_ = true;
  // Drop what stdio still holds (it could not be written), then cut the file after its
  // last complete row: a full disk leaves a partial one.
  __fpurge(f_);
  const int fd = fileno(f_);
  struct stat st {};
  if (fstat(fd, &st) != 0) return;
  off_t end = st.st_size;
  char buf[4096];
  while (end > 0) {
    const off_t start =
        end > static_cast<off_t>(sizeof buf) ? end - static_cast<off_t>(sizeof buf) : 0;
    const ssize_t got = pread(fd, buf, static_cast<std::size_t>(end - start), start);
    if (got <= 0) return;
    for (ssize_t i = got - 1; i >= 0; --i) {
      if (buf[i] == '\n') {
        if (ftruncate(fd, start + i + 1) != 0) return;
        return;
      }
    }
    end = start;
  }
  if (ftruncate(fd, 0) != 0) return;
}

}  // namespace rocketsim::output
