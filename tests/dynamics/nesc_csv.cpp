#include "nesc_csv.h"

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace rocketsim::test {
namespace {

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    if (!cell.empty() && cell.back() == '\r') cell.pop_back();
    out.push_back(cell);
  }
  return out;
}

}  // namespace

const std::vector<double>& CsvColumns::Col(const std::string& name) const {
  auto it = columns.find(name);
  if (it == columns.end()) throw std::runtime_error(path + ": no column '" + name + "'");
  return it->second;
}

CsvColumns ReadCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot open reference data file " + path);
  CsvColumns csv;
  csv.path = path;
  std::string line;
  if (!std::getline(in, line)) throw std::runtime_error(path + ": empty file");
  std::size_t line_no = 1;
  // rocketsim's own files start with a "# rocketsim run_id=..." comment line.
  while (line.rfind('#', 0) == 0) {
    if (!std::getline(in, line))
      throw std::runtime_error(path + ": no header after the comment lines");
    ++line_no;
  }
  const std::vector<std::string> names = Split(line);
  std::vector<std::vector<double>*> slots;  // nullptr for a repeated name (ignored)
  for (const auto& n : names) {
    auto [it, inserted] = csv.columns.try_emplace(n);
    slots.push_back(inserted ? &it->second : nullptr);
  }
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line == "\r") continue;
    const std::vector<std::string> cells = Split(line);
    if (cells.size() != names.size()) {
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": expected " +
                               std::to_string(names.size()) + " cells, got " +
                               std::to_string(cells.size()));
    }
    for (std::size_t i = 0; i < cells.size(); ++i) {
      char* end = nullptr;
      const double v = std::strtod(cells[i].c_str(), &end);
      if (end == cells[i].c_str()) {
        throw std::runtime_error(path + ":" + std::to_string(line_no) + ": not a number: '" +
                                 cells[i] + "'");
      }
      if (slots[i]) slots[i]->push_back(v);
    }
    ++csv.rows;
  }
  if (csv.rows == 0) throw std::runtime_error(path + ": no data rows");
  return csv;
}

std::string NescPath(const std::string& case_dir, const std::string& file) {
  return std::string(ROCKETSIM_NESC_DIR) + "/" + case_dir + "/" + file;
}

}  // namespace rocketsim::test
