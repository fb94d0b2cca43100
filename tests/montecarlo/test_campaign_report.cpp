// One campaign report everywhere: `rocketsim montecarlo` and `rocketsim plot` on its directory
// print the same table, and each of its figures is summary.json's.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "montecarlo/campaign_report.h"

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const std::string kSmall = std::string(ROCKETSIM_SOURCE_DIR) + "/tests/montecarlo/data/small.yaml";

// Runs the command line with `args`; its stdout, and its exit status in *status.
std::string Cli(const std::string& args, int* status) {
  const std::string cmd = std::string(ROCKETSIM_BINARY) + " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  std::string out;
  char buf[4096];
  for (std::size_t n; p != nullptr && (n = std::fread(buf, 1, sizeof buf, p)) > 0;)
    out.append(buf, n);
  const int st = p != nullptr ? pclose(p) : -1;
  *status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  return out;
}

std::vector<std::string> Words(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> out;
  for (std::string w; in >> w;) out.push_back(w);
  return out;
}

// The table's lines per configuration as {column: cell} (the header names the columns; the
// lines end at the first that does not have as many cells).
std::map<std::string, std::map<std::string, std::string>> ConfigRows(const std::string& table) {
  std::istringstream in(table);
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> head = Words(line);
  std::map<std::string, std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    const std::vector<std::string> cells = Words(line);
    if (cells.size() != head.size()) break;
    for (std::size_t i = 0; i < head.size(); ++i) rows[cells[0]][head[i]] = cells[i];
  }
  return rows;
}

std::string Fixed(const json& v, int decimals) {
  if (v.is_null()) return "-";
  char b[32];
  std::snprintf(b, sizeof b, "%.*f", decimals, v.get<double>());
  return b;
}

class CampaignReportCommands : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = (fs::path(::testing::TempDir()) / ("rocketsim_report_" + std::to_string(::getpid())))
               .string();
    fs::remove_all(dir_);
    int status = 0;
    montecarlo_out_ = Cli("montecarlo " + kSmall + " --runs 6 --jobs 2 --out " + dir_, &status);
    montecarlo_status_ = status;
    plot_out_ = Cli("plot " + dir_ + " --out " + dir_ + "/plots", &status);
    plot_status_ = status;
    std::ifstream in(fs::path(dir_) / "summary.json");
    if (in) summary_ = json::parse(in);
  }
  static void TearDownTestSuite() { fs::remove_all(dir_); }

  // montecarlo's table: its output before the line naming the outputs.
  static std::string Table() {
    return montecarlo_out_.substr(0, montecarlo_out_.find("outputs in "));
  }

  static inline std::string dir_, montecarlo_out_, plot_out_;
  static inline int montecarlo_status_ = -1, plot_status_ = -1;
  static inline json summary_;
};

TEST_F(CampaignReportCommands, PlotPrintsTheTableMontecarloPrinted) {
  ASSERT_EQ(montecarlo_status_, 0) << montecarlo_out_;
  ASSERT_EQ(plot_status_, 0) << plot_out_;
  ASSERT_NE(montecarlo_out_.find("outputs in "), std::string::npos) << montecarlo_out_;
  // The table, a blank line, then the PNGs written.
  ASSERT_EQ(plot_out_.substr(0, Table().size() + 1), Table() + "\n") << plot_out_;
  EXPECT_NE(plot_out_.find(".png", Table().size()), std::string::npos) << plot_out_;
}

TEST_F(CampaignReportCommands, EveryFigureOfTheTableIsTheSummarys) {
  ASSERT_EQ(montecarlo_status_, 0) << montecarlo_out_;
  const auto rows = ConfigRows(Table());
  const json& configs = summary_.at("configurations");
  ASSERT_EQ(rows.size(), configs.size()) << Table();
  ASSERT_EQ(configs.size(), 3u);
  long faulty = 0;
  for (const json& c : configs) {
    const std::string name = c["name"].get<std::string>() + (c["flies"].get<bool>() ? "*" : "");
    SCOPED_TRACE(name);
    ASSERT_EQ(rows.count(name), 1u) << Table();
    const auto& r = rows.at(name);
    EXPECT_EQ(r.at("runs"), std::to_string(c["runs"].get<long>()));
    EXPECT_EQ(r.at("failed"), std::to_string(c["failed_runs"].get<long>()));
    EXPECT_EQ(r.at("faulty"), std::to_string(c["faulty_runs"].get<long>()));
    EXPECT_EQ(r.at("excl"), std::to_string(c["excluded_at_onset"]["k"].get<long>()));
    EXPECT_EQ(r.at("missed"), Fixed(c["missed_detection"]["rate"], 4));
    EXPECT_EQ(r.at("correct_iso"), Fixed(c["correct_isolation"]["rate"], 4));
    EXPECT_EQ(r.at("mission_FA"), Fixed(c["per_mission_false_alarm"]["rate"], 4));
    EXPECT_EQ(r.at("sample_FA"), Fixed(c["per_sample_false_alarm"]["rate"], 4));
    const json& d = c["detection_delay_s"];
    EXPECT_EQ(r.at("delay_med"), d.is_null() ? "-" : Fixed(d["median"], 2));
    EXPECT_EQ(r.at("delay_p95"), d.is_null() ? "-" : Fixed(d["p95"], 2));
    faulty += c["faulty_runs"].get<long>();
  }
  EXPECT_GT(faulty, 0);  // the campaign scores detections, not only false alarms
}

TEST_F(CampaignReportCommands, SummaryReadsBackToTheSameReport) {
  ASSERT_EQ(montecarlo_status_, 0) << montecarlo_out_;
  const rocketsim::montecarlo::CampaignReport r = rocketsim::montecarlo::ReportFromJson(summary_);
  EXPECT_EQ(rocketsim::montecarlo::ReportJson(r), summary_);
  EXPECT_EQ(rocketsim::montecarlo::CampaignTable(r), Table());
  EXPECT_THROW(rocketsim::montecarlo::ReportFromJson(json{{"campaign", "x"}}), std::runtime_error);
}

}  // namespace
