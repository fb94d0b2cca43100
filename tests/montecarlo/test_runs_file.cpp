// runs.csv resume support on synthetic files: complete runs, a truncated last line (as after
// a kill), partial runs, header checks, and an interrupted-then-resumed executor run.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>

#include "montecarlo/executor.h"
#include "montecarlo/runs_file.h"

namespace mc = rocketsim::montecarlo;
namespace fs = std::filesystem;

namespace {

const std::string kHeader = "run,t_s,x_m";
constexpr int kRows = 2;

class RunsFile : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("rocketsim_mc_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
            std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = dir_ / "runs.csv";
  }
  void TearDown() override { fs::remove_all(dir_); }
  void Write(const std::string& text) { std::ofstream(path_, std::ios::binary) << text; }
  std::string Read() const {
    std::ifstream in(path_, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  fs::path dir_, path_;
};

const std::string kComplete = kHeader + "\n0,0,a\n0,1,b\n2,0,c\n2,1,d\n";

}  // namespace

TEST_F(RunsFile, CompleteRuns) {
  Write(kComplete);
  EXPECT_EQ(mc::ReadCompletedRuns(path_, kHeader, kRows), (std::set<long>{0, 2}));
  EXPECT_EQ(mc::PrepareRunsFile(path_, kHeader, kRows), (std::set<long>{0, 2}));
  EXPECT_EQ(Read(), kComplete);  // nothing to remove
}

TEST_F(RunsFile, TruncatedLastLineIsIgnoredAndCut) {
  // Run 5's second row was cut mid-line: "5,1,f" has no '\n'. Run 5 has one complete row.
  Write(kComplete + "5,0,e\n5,1,f");
  EXPECT_EQ(mc::ReadCompletedRuns(path_, kHeader, kRows), (std::set<long>{0, 2}));
  mc::TruncateToLastCompleteLine(path_);
  EXPECT_EQ(Read(), kComplete + "5,0,e\n");
  mc::TruncateToLastCompleteLine(path_);  // idempotent
  EXPECT_EQ(Read(), kComplete + "5,0,e\n");
}

TEST_F(RunsFile, PrepareRemovesPartialRunAndTruncatedLine) {
  Write(kComplete + "5,0,e\n5,1,f");
  EXPECT_EQ(mc::PrepareRunsFile(path_, kHeader, kRows), (std::set<long>{0, 2}));
  EXPECT_EQ(Read(), kComplete);
  EXPECT_FALSE(fs::exists(path_.string() + ".tmp"));
  // Re-running run 5 and appending gives each run exactly once.
  std::ofstream(path_, std::ios::app) << "5,0,e\n5,1,f\n";
  EXPECT_EQ(mc::ReadCompletedRuns(path_, kHeader, kRows), (std::set<long>{0, 2, 5}));
}

TEST_F(RunsFile, PrepareOnlyTruncatesWhenNoPartialRun) {
  Write(kComplete + "7,0,");  // run 7 has no complete row
  EXPECT_EQ(mc::PrepareRunsFile(path_, kHeader, kRows), (std::set<long>{0, 2}));
  EXPECT_EQ(Read(), kComplete);
}

TEST_F(RunsFile, PartialRunInTheMiddleIsRemoved) {
  // Not produced by the executor's sink (it writes a run's rows together), but handled.
  Write(kHeader + "\n0,0,a\n1,0,x\n0,1,b\n");
  EXPECT_EQ(mc::ReadCompletedRuns(path_, kHeader, kRows), (std::set<long>{0}));
  mc::RewriteWithoutRuns(path_, {1});
  EXPECT_EQ(Read(), kHeader + "\n0,0,a\n0,1,b\n");
  mc::RewriteWithoutRuns(path_, {0, 42});
  EXPECT_EQ(Read(), kHeader + "\n");
}

TEST_F(RunsFile, MissingEmptyOrTruncatedHeader) {
  EXPECT_TRUE(mc::ReadCompletedRuns(path_, kHeader, kRows).empty());
  mc::TruncateToLastCompleteLine(path_);  // no-op, does not create the file
  EXPECT_FALSE(fs::exists(path_));
  EXPECT_TRUE(mc::PrepareRunsFile(path_, kHeader, kRows).empty());
  EXPECT_EQ(Read(), kHeader + "\n");
  for (const std::string& text : {std::string(), std::string("run,t"), kHeader}) {
    Write(text);
    EXPECT_TRUE(mc::ReadCompletedRuns(path_, kHeader, kRows).empty()) << text;
    EXPECT_TRUE(mc::PrepareRunsFile(path_, kHeader, kRows).empty()) << text;
    EXPECT_EQ(Read(), kHeader + "\n") << text;
  }
  Write("run,t");
  mc::TruncateToLastCompleteLine(path_);
  EXPECT_EQ(Read(), "");
}

TEST_F(RunsFile, HeaderMismatchNamesFileAndBothHeaders) {
  Write("run,t_s,y_m\n0,0,a\n0,1,b\n");
  try {
    mc::ReadCompletedRuns(path_, kHeader, kRows);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(path_.string()), std::string::npos) << what;
    EXPECT_NE(what.find("run,t_s,y_m"), std::string::npos) << what;
    EXPECT_NE(what.find(kHeader), std::string::npos) << what;
  }
  EXPECT_THROW(mc::PrepareRunsFile(path_, kHeader, kRows), std::runtime_error);
  EXPECT_EQ(Read(), "run,t_s,y_m\n0,0,a\n0,1,b\n");  // untouched
}

TEST_F(RunsFile, MalformedContentThrows) {
  Write(kHeader + "\nx,0,a\n");
  EXPECT_THROW(mc::ReadCompletedRuns(path_, kHeader, kRows), std::runtime_error);
  Write(kHeader + "\n\n");
  EXPECT_THROW(mc::ReadCompletedRuns(path_, kHeader, kRows), std::runtime_error);
  // More rows than rows_per_run: written with another rows_per_run, or duplicated.
  Write(kComplete + "0,2,z\n");
  EXPECT_THROW(mc::ReadCompletedRuns(path_, kHeader, kRows), std::runtime_error);
  EXPECT_THROW(mc::ReadCompletedRuns(path_, kHeader, 0), std::invalid_argument);
  // A single-column file and negative indices are fine.
  Write("run\n-3\n4\n");
  EXPECT_EQ(mc::ReadCompletedRuns(path_, "run", 1), (std::set<long>{-3, 4}));
}

// Interrupted executor run (cancelled, then a kill leaves half a run), resumed: every run's
// rows appear exactly once.
TEST_F(RunsFile, ResumeWithExecutorNeverDuplicates) {
  auto work = [](long i) {
    return std::to_string(i) + ",0," + std::to_string(2 * i) + "\n" + std::to_string(i) + ",1," +
           std::to_string(3 * i) + "\n";
  };
  std::vector<long> all;
  for (long i = 0; i < 20; ++i) all.push_back(i);

  std::set<long> done = mc::PrepareRunsFile(path_, kHeader, kRows);
  EXPECT_TRUE(done.empty());
  std::atomic<bool> cancel{false};
  {
    std::ofstream out(path_, std::ios::app | std::ios::binary);
    long sunk = 0;
    mc::RunIndices(
        all, 3, work,
        [&](long, const std::string& rows) {
          out << rows << std::flush;
          if (++sunk == 8) cancel = true;
        },
        &cancel);
    out << "19,0,38\n19,1,5";  // killed while writing run 19
  }
  done = mc::PrepareRunsFile(path_, kHeader, kRows);
  EXPECT_GE(done.size(), 8u);
  EXPECT_FALSE(done.contains(19));

  std::vector<long> todo;
  for (long i : all)
    if (!done.contains(i)) todo.push_back(i);
  {
    std::ofstream out(path_, std::ios::app | std::ios::binary);
    mc::RunIndices(todo, 4, work,
                   [&](long, const std::string& rows) { out << rows << std::flush; });
  }
  EXPECT_EQ(mc::ReadCompletedRuns(path_, kHeader, kRows), std::set<long>(all.begin(), all.end()));
  std::map<std::string, int> lines;
  std::istringstream in(Read());
  for (std::string line; std::getline(in, line);) ++lines[line];
  EXPECT_EQ(lines.size(), 1u + 2 * all.size());
  for (const auto& [line, count] : lines) EXPECT_EQ(count, 1) << line;
}
