#include "montecarlo/runs_file.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <functional>
#include <map>
#include <stdexcept>

namespace rocketsim::montecarlo {
namespace {

namespace fs = std::filesystem;

std::runtime_error Error(const fs::path& path, const std::string& what) {
  return std::runtime_error(path.string() + ": " + what);
}

// Calls line_fn(line, number) for each complete line ('\n' stripped; number 1-based) and
// returns the byte size of the complete lines. A missing file has no lines.
std::uintmax_t ForEachCompleteLine(const fs::path& path,
                                   const std::function<void(const std::string&, long)>& line_fn) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    if (!fs::exists(path)) return 0;
    throw Error(path, "cannot open for reading");
  }
  std::uintmax_t bytes = 0;
  std::string line;
  // getline sets eof only when the line had no '\n' (a truncated last line: ignored).
  for (long number = 1; std::getline(in, line) && !in.eof(); ++number) {
    line_fn(line, number);
    bytes += line.size() + 1;
  }
  if (in.bad()) throw Error(path, "read error");
  return bytes;
}

long RunOf(const fs::path& path, const std::string& line, long number) {
  const char* end = line.data() + std::min(line.find(','), line.size());
  long run = 0;
  const auto [ptr, ec] = std::from_chars(line.data(), end, run);
  if (ec != std::errc{} || ptr != end)
    throw Error(path,
                "line " + std::to_string(number) + " has no integer run index: '" + line + "'");
  return run;
}

struct Scan {
  bool has_header = false;   // a complete first line exists (and matched)
  std::map<long, int> rows;  // complete data lines per run
};

Scan ScanFile(const fs::path& path, const std::string& expected_header, int rows_per_run) {
  if (rows_per_run < 1) throw std::invalid_argument("runs file: rows_per_run must be >= 1");
  Scan s;
  ForEachCompleteLine(path, [&](const std::string& line, long number) {
    if (number == 1) {
      if (line != expected_header)
        throw Error(path,
                    "header mismatch: file has '" + line + "', expected '" + expected_header + "'");
      s.has_header = true;
      return;
    }
    const long run = RunOf(path, line, number);
    if (++s.rows[run] > rows_per_run)
      throw Error(path, "run " + std::to_string(run) + " has more than " +
                            std::to_string(rows_per_run) + " rows (line " + std::to_string(number) +
                            ")");
  });
  return s;
}

}  // namespace

std::set<long> ReadCompletedRuns(const fs::path& path, const std::string& expected_header,
                                 int rows_per_run) {
  std::set<long> done;
  for (const auto& [run, n] : ScanFile(path, expected_header, rows_per_run).rows)
    if (n == rows_per_run) done.insert(run);
  return done;
}

void TruncateToLastCompleteLine(const fs::path& path) {
  if (!fs::exists(path)) return;
  const std::uintmax_t bytes = ForEachCompleteLine(path, [](const std::string&, long) {});
  if (bytes != fs::file_size(path)) fs::resize_file(path, bytes);
}

void RewriteWithoutRuns(const fs::path& path, const std::set<long>& runs) {
  fs::path tmp = path;
  tmp += ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error(tmp, "cannot open for writing");
    ForEachCompleteLine(path, [&](const std::string& line, long number) {
      if (number == 1 || !runs.contains(RunOf(path, line, number))) out << line << '\n';
    });
    out.close();
    if (!out) throw Error(tmp, "write error");
  }
  fs::rename(tmp, path);
}

std::set<long> PrepareRunsFile(const fs::path& path, const std::string& expected_header,
                               int rows_per_run) {
  const Scan s = ScanFile(path, expected_header, rows_per_run);
  if (!s.has_header) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << expected_header << '\n';
    out.close();
    if (!out) throw Error(path, "cannot write header");
    return {};
  }
  std::set<long> done, partial;
  for (const auto& [run, n] : s.rows) (n == rows_per_run ? done : partial).insert(run);
  if (partial.empty())
    TruncateToLastCompleteLine(path);
  else
    RewriteWithoutRuns(path, partial);
  return done;
}

}  // namespace rocketsim::montecarlo
