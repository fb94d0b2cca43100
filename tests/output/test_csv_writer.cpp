// The background CSV writer: every value reads back to the same double whatever the block
// size (so whether or not the writer thread runs), rows keep their order, integral values
// print as integers, what was written survives without a Flush(), and a failing disk is
// reported.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "output/csv_writer.h"

namespace {

using rocketsim::output::CsvWriter;
using rocketsim::output::OutputError;

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("rocketsim_test_csv_" + name)).string();
}

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> Split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
  return out;
}

bool SameBits(double a, double b) {
  if (std::isnan(a)) return std::isnan(b);
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Values that stress the formatting: random magnitudes over the whole range, integers
// near and beyond 2^53, signed zeros, subnormals, infinities and NaN.
std::vector<double> TestValues(std::size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_int_distribution<int> e(-310, 308);
  const double special[] = {0.0,
                            -0.0,
                            1.0,
                            -1.0,
                            100000.0,
                            1e15,
                            9007199254740991.0,
                            9007199254740992.0,
                            9007199254740993.0 * 2,
                            0.1,
                            1.0 / 3.0,
                            4.9e-324,
                            -2.2250738585072014e-308,
                            1.7976931348623157e308,
                            std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(),
                            std::numeric_limits<double>::quiet_NaN()};
  std::vector<double> v(special, special + std::size(special));
  while (v.size() < n) v.push_back(u(rng) * std::pow(10.0, e(rng)));
  v.resize(n);
  return v;
}

void WriteRows(const std::string& path, const std::vector<double>& v, std::size_t cols,
               std::size_t rows_per_block) {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < cols; ++i) names.push_back("c" + std::to_string(i));
  CsvWriter w(path, names, rows_per_block);
  for (std::size_t r = 0; r + cols <= v.size(); r += cols) w.Row(v.data() + r);
  w.Flush();
}

TEST(CsvWriter, EveryValueReadsBackToTheSameDoubleWhateverTheBlockSize) {
  const std::size_t cols = 7;
  const std::vector<double> v = TestValues(7 * 5000);
  const std::string in_caller = TempPath("caller.csv"), threaded = TempPath("threaded.csv");
  WriteRows(in_caller, v, cols, 100000);  // never fills a block: formatted by the caller
  WriteRows(threaded, v, cols, 3);        // 1,667 blocks through the writer thread
  const auto a = Lines(in_caller), b = Lines(threaded);
  ASSERT_EQ(a.size(), 5001u);
  EXPECT_EQ(a, b);
  EXPECT_EQ(a[0], "c0,c1,c2,c3,c4,c5,c6");
  for (std::size_t r = 1; r < a.size(); ++r) {
    const auto f = Split(a[r]);
    ASSERT_EQ(f.size(), cols) << a[r];
    for (std::size_t i = 0; i < cols; ++i) {
      const double x = v[(r - 1) * cols + i];
      const double back = std::strtod(f[i].c_str(), nullptr);
      EXPECT_TRUE(SameBits(x, back)) << "row " << r << ": " << f[i];
    }
  }
  std::filesystem::remove(in_caller);
  std::filesystem::remove(threaded);
}

TEST(CsvWriter, IntegralValuesPrintAsIntegers) {
  const std::string path = TempPath("int.csv");
  const std::vector<double> row = {100000.0, -0.0, 0.0, 3.0, -12.0, 0.5, 1e20};
  WriteRows(path, row, row.size(), 4);
  const auto lines = Lines(path);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[1], "100000,-0,0,3,-12,0.5,1e+20");
  std::filesystem::remove(path);
}

TEST(CsvWriter, RowsSurviveWithoutFlush) {
  const std::string path = TempPath("noflush.csv");
  {
    CsvWriter w(path, {"a", "b"}, 4);
    for (int i = 0; i < 10; ++i) {
      const double row[2] = {static_cast<double>(i), 0.25 * i};
      w.Row(row);
    }
  }  // destroyed with two blocks handed over and two rows still filling
  const auto lines = Lines(path);
  ASSERT_EQ(lines.size(), 11u);
  EXPECT_EQ(lines[10], "9,2.25");
  std::filesystem::remove(path);
}

TEST(CsvWriter, AFullDiskIsReported) {
  if (!std::filesystem::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  bool thrown = false;
  try {
    CsvWriter w("/dev/full", {"a", "b", "c"}, 8);
    const double row[3] = {1.0 / 3.0, 2.0 / 3.0, 1.0 / 7.0};
    for (int i = 0; i < 100000; ++i) w.Row(row);
    w.Flush();
  } catch (const OutputError& e) {
    thrown = true;
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(thrown);
}

TEST(CsvWriter, AnUnwritablePathIsReported) {
  EXPECT_THROW(CsvWriter("/nonexistent-dir/x.csv", {"a"}), OutputError);
}

}  // namespace
