// Where rows of a numeric table go: a CSV file (CsvWriter, csv_writer.h) or memory
// (ColumnTable, for callers that read a run's tables directly, such as the Python module).
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace rocketsim::output {

class TableSink {
 public:
  virtual ~TableSink() = default;
  virtual std::size_t columns() const = 0;
  // Exactly columns() values.
  virtual void Row(const double* values) = 0;
  void Row(const std::vector<double>& values) { Row(values.data()); }
};

// A table held column by column (each column one contiguous array), so that a whole
// column can be handed over without copying.
class ColumnTable final : public TableSink {
 public:
  // reserve_rows: capacity taken at once (no reallocation while the rows fit).
  explicit ColumnTable(std::vector<std::string> names, std::size_t reserve_rows = 0)
      : names_(std::move(names)) {
    cols_.resize(names_.size());
    for (auto& c : cols_) c.reserve(reserve_rows);
  }
  using TableSink::Row;
  std::size_t columns() const override { return names_.size(); }
  void Row(const double* values) override {
    for (std::size_t i = 0; i < cols_.size(); ++i) cols_[i].push_back(values[i]);
  }
  std::size_t rows() const { return cols_.empty() ? 0 : cols_[0].size(); }
  const std::vector<std::string>& names() const { return names_; }
  const std::vector<double>& column(std::size_t i) const { return cols_[i]; }
  // The column's storage, to be moved out (the table is then no longer whole).
  std::vector<double>& mutable_column(std::size_t i) { return cols_[i]; }

 private:
  std::vector<std::string> names_;
  std::vector<std::vector<double>> cols_;
};

}  // namespace rocketsim::output
