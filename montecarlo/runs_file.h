// Resume support for a streamed Monte Carlo CSV (runs.csv).
//
// Format: a header line, then data lines whose first column is the run index (decimal
// integer). Every run has exactly `rows_per_run` rows, written together by the executor's
// sink; runs appear in completion order. A line is complete only if it ends with '\n'; a
// kill can leave a truncated last line and, with buffered output, a run with only some of
// its rows at the end of the file.
//
// To resume: completed = PrepareRunsFile(path, header, rows_per_run), then open the file in
// append mode and run only the indices not in `completed`. PrepareRunsFile removes every row
// of incomplete runs, so a re-run never duplicates rows.
#pragma once

#include <filesystem>
#include <set>
#include <string>

namespace rocketsim::montecarlo {

// Run indices with exactly rows_per_run complete rows. Read-only. A missing or empty file,
// or one whose header line is not complete yet, has no completed runs. Throws
// std::runtime_error (naming the file) if the header differs from `expected_header` (given
// without '\n'; the message quotes both), if a complete data line has no integer first
// column, if a run has more than rows_per_run rows (the file was written with another
// rows_per_run, or rows were duplicated), or if the file cannot be read.
std::set<long> ReadCompletedRuns(const std::filesystem::path& path,
                                 const std::string& expected_header, int rows_per_run);

// Cuts the file after its last '\n' (removes a truncated last line; no-op if there is none,
// or if the file is missing). The file's content is not otherwise checked.
void TruncateToLastCompleteLine(const std::filesystem::path& path);

// Rewrites the file without the data lines of `runs` and without a truncated last line; the
// header (first line) is kept. Writes a temporary file next to it and renames it over the
// original, so a crash leaves either the old or the new file. Throws std::runtime_error on a
// data line without an integer first column or on I/O failure.
void RewriteWithoutRuns(const std::filesystem::path& path, const std::set<long>& runs);

// Makes the file ready for appending and returns its completed runs (as ReadCompletedRuns,
// same exceptions). A missing or empty file (or one holding only a truncated header) is
// (re)created holding just the header line. Otherwise rows of incomplete runs and a truncated
// last line are removed (RewriteWithoutRuns if there are incomplete runs, else
// TruncateToLastCompleteLine).
std::set<long> PrepareRunsFile(const std::filesystem::path& path,
                               const std::string& expected_header, int rows_per_run);

}  // namespace rocketsim::montecarlo
