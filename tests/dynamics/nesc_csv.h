// Minimal reader for the NESC check-case reference CSVs (header row of column names, then rows of
// numbers). Test-only helper.
#pragma once

#include <map>
#include <string>
#include <vector>

namespace rocketsim::test {

struct CsvColumns {
  std::string path;
  std::map<std::string, std::vector<double>> columns;  // first occurrence of a repeated name
  std::size_t rows = 0;

  bool Has(const std::string& name) const { return columns.count(name) != 0; }
  // Throws std::runtime_error naming the file if the column is absent.
  const std::vector<double>& Col(const std::string& name) const;
};

// Throws std::runtime_error if the file cannot be opened, is empty, or a row is malformed.
CsvColumns ReadCsv(const std::string& path);

// Absolute path of a file of the NESC reference data in tests/data/nesc (ROCKETSIM_NESC_DIR).
std::string NescPath(const std::string& case_dir, const std::string& file);

}  // namespace rocketsim::test
