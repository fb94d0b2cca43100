// A numeric CSV file with a header row (after an optional '#' comment line), written in the
// background.
//
// Row() only copies the values into a block of rows; a full block goes to a writer thread
// that formats it (the shortest text that reads back to the same double, std::to_chars;
// integral values as integers; NaN as "nan", infinities as "inf"/"-inf") and writes it,
// while the flight goes on. At most two blocks exist per file (one filling, one being
// written), so memory does not grow with the flight, and a caller that outruns the disk
// waits. A file that never fills a block is formatted by the caller and never starts a
// thread. The bytes written are the same whatever the threads' timing.
//
// Flush() writes everything given so far and reports any write failure as OutputError (so
// does the next Row() after a failed write). After a failure nothing more is written and
// the file is cut after its last whole row. The destructor writes what is pending and
// closes the file, so the rows a run produced before a failure are kept.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "output/table_sink.h"

namespace rocketsim::output {

class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class CsvWriter final : public TableSink {
 public:
  // rows_per_block: rows handed to the writer thread at a time. A non-empty comment is
  // written as the first line, after "# " (the run id, output/run_id.h), before the header.
  CsvWriter(const std::string& path, const std::vector<std::string>& columns,
            std::size_t rows_per_block = 512, const std::string& comment = "");
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  std::size_t columns() const override { return n_; }
  // Exactly columns() values.
  using TableSink::Row;
  void Row(const double* values) override;
  void Flush();

 private:
  void Submit();                                 // hands the filling block to the writer thread
  void Write(const std::vector<double>& block);  // formats and writes whole rows
  void WaitIdle(std::unique_lock<std::mutex>& lock);
  void ThrowIfFailed();
  void Fail(const std::string& why);  // records the first failure (any thread)
  void TrimToWholeRows();             // after a failure: the file ends on its last whole row
  void Worker();

  std::FILE* f_ = nullptr;
  std::size_t n_ = 0;
  std::size_t rows_per_block_;
  std::string path_;
  std::vector<double> filling_;  // rows not yet handed over
  std::vector<char> text_;       // the writer's formatting buffer

  std::thread thread_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<double> pending_;      // guarded by mu_: the block being written
  bool has_pending_ = false;         // guarded by mu_
  bool stop_ = false;                // guarded by mu_
  std::string error_;                // guarded by mu_: the first write failure
  std::atomic<bool> failed_{false};  // error_ is set
  bool trimmed_ = false;
};

}  // namespace rocketsim::output
