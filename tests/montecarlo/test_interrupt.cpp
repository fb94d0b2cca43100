// SIGINT and SIGTERM end runs and campaigns cleanly: every file on whole rows, KML closed,
// summary.json "interrupted", exit status 128 + signal, and a campaign resumable.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

namespace fs = std::filesystem;

std::string Read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

long Lines(const std::string& path) {
  const std::string t = Read(path);
  return static_cast<long>(std::count(t.begin(), t.end(), '\n'));
}

// Every line ends with '\n' and has as many fields as the header.
void ExpectWholeRows(const std::string& path) {
  const std::string t = Read(path);
  ASSERT_FALSE(t.empty()) << path;
  EXPECT_EQ(t.back(), '\n') << path << " ends mid-row";
  std::istringstream in(t);
  std::string line;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {  // the run id comment line
  }
  const auto fields = std::count(line.begin(), line.end(), ',');
  long n = 0;
  while (std::getline(in, line)) {
    ++n;
    ASSERT_EQ(std::count(line.begin(), line.end(), ','), fields) << path << " row " << n;
  }
  EXPECT_GT(n, 0) << path;
}

// Starts the binary with args, waits until `file` has at least `lines` lines, sends `sig`
// and returns the exit status (-1: did not exit normally).
int InterruptWhen(const std::vector<std::string>& args, const std::string& file, long lines,
                  int sig) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    std::vector<char*> argv{const_cast<char*>(ROCKETSIM_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(ROCKETSIM_BINARY, argv.data());
    _exit(127);
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (std::chrono::steady_clock::now() < deadline && Lines(file) < lines) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, sig);
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs the binary with a 1 MiB limit on the size of any file it writes (RLIMIT_FSIZE, with
// SIGXFSZ ignored, so a write beyond it fails as on a full disk) and returns its exit status.
int RunWithFileSizeLimit(const std::vector<std::string>& args) {
  const pid_t pid = fork();
  if (pid == 0) {
    const int devnull = ::open("/dev/null", O_WRONLY);
    dup2(devnull, 1);
    dup2(devnull, 2);
    signal(SIGXFSZ, SIG_IGN);
    const rlimit lim{1 << 20, 1 << 20};
    setrlimit(RLIMIT_FSIZE, &lim);
    std::vector<char*> argv{const_cast<char*>(ROCKETSIM_BINARY)};
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(ROCKETSIM_BINARY, argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string Tmp(const std::string& tag) {
  const fs::path p =
      fs::temp_directory_path() / ("rocketsim_interrupt_" + std::to_string(::getpid()) + "_" + tag);
  fs::remove_all(p);
  return p.string();
}

// A 5,000 s flight (about 5 s of wall time) interrupted once its FDI file has 2,000 rows.
TEST(Interrupt, RunEndsOnWholeRowsWithAnInterruptedSummary) {
  const std::string out = Tmp("run");
  const int code =
      InterruptWhen({"run", "paper_no_fault", "--set", "duration_s=5000", "--out", out},
                    out + "/fdi_gyro.csv", 2000, SIGINT);
  EXPECT_EQ(code, 130);
  const nlohmann::json s = nlohmann::json::parse(Read(out + "/summary.json"));
  EXPECT_EQ(s["status"], "interrupted");
  EXPECT_EQ(s["terminated_by"], "interrupt");
  EXPECT_GT(s["interrupted_at_s"].get<double>(), 0.0);
  EXPECT_LT(s["interrupted_at_s"].get<double>(), 5000.0);
  for (const char* f : {"trajectory.csv", "fdi_gyro.csv", "fdi_accel.csv", "navigation.csv"}) {
    ExpectWholeRows(out + "/" + f);
  }
  const std::string kml = Read(out + "/trajectory.kml");
  EXPECT_NE(kml.rfind("</kml>\n"), std::string::npos);
  fs::remove_all(out);
}

// A campaign stopped by SIGTERM keeps whole rows and finishes with --resume.
TEST(Interrupt, CampaignStopsBetweenFlightsAndResumes) {
  const std::string small = std::string(ROCKETSIM_SOURCE_DIR) + "/tests/montecarlo/data/small.yaml";
  const std::string out = Tmp("campaign");
  const int code = InterruptWhen({"montecarlo", small, "--runs", "40", "--jobs", "2", "--out", out},
                                 out + "/runs.csv", 1 + 3 * 2, SIGTERM);
  EXPECT_EQ(code, 143);
  ExpectWholeRows(out + "/runs.csv");
  const long done = Lines(out + "/runs.csv") - 1;
  EXPECT_EQ(done % 3, 0);  // whole runs: 3 configurations each
  EXPECT_LT(done, 3 * 40);
  const std::string cmd = std::string(ROCKETSIM_BINARY) + " montecarlo " + small +
                          " --runs 40 --jobs 2 --resume --out " + out + " > /dev/null 2>&1";
  const int st = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(st));
  EXPECT_EQ(WEXITSTATUS(st), 0);
  EXPECT_EQ(Lines(out + "/runs.csv"), 1 + 3 * 40);
  fs::remove_all(out);
}

// Interrupted during its calibration flights, a calibrating campaign keeps them whole and
// flies no run; --resume completes the calibration and then gives the same runs and summary
// as a campaign never interrupted.
TEST(Interrupt, CalibrationStopsBetweenFlightsAndResumes) {
  const std::string campaign =
      std::string(ROCKETSIM_SOURCE_DIR) + "/tests/montecarlo/data/small_calibrated.yaml";
  const std::string out = Tmp("calibration"), whole = Tmp("calibration_whole");
  const int code = InterruptWhen({"montecarlo", campaign, "--jobs", "2", "--out", out},
                                 out + "/calibration.csv", 1 + 4, SIGINT);
  EXPECT_EQ(code, 130);
  ExpectWholeRows(out + "/calibration.csv");
  EXPECT_LT(Lines(out + "/calibration.csv"), 1 + 40);
  EXPECT_EQ(Lines(out + "/runs.csv"), 1);  // the header only
  EXPECT_FALSE(fs::exists(out + "/summary.json"));
  auto run = [](const std::string& args) {
    const int st = std::system(
        (std::string(ROCKETSIM_BINARY) + " montecarlo " + args + " > /dev/null 2>&1").c_str());
    return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  };
  ASSERT_EQ(run(campaign + " --jobs 2 --resume --out " + out), 0);
  ASSERT_EQ(run(campaign + " --jobs 2 --out " + whole), 0);
  EXPECT_EQ(Lines(out + "/calibration.csv"), 1 + 40);
  EXPECT_EQ(Read(out + "/summary.json"), Read(whole + "/summary.json"));
  fs::remove_all(out);
  fs::remove_all(whole);
}

// A write that fails (here: fdi_gyro.csv reaches the size limit after about 20 s) stops the
// flight at once; every file ends on a whole row, the KML is closed, and summary.json, in
// the space reserved at the start, says why.
TEST(WriteFailure, FlightStopsAndSummarySaysWhy) {
  const std::string out = Tmp("fsize");
  EXPECT_EQ(
      RunWithFileSizeLimit({"run", "paper_no_fault", "--set", "duration_s=300", "--out", out}), 3);
  const nlohmann::json s = nlohmann::json::parse(Read(out + "/summary.json"));
  EXPECT_EQ(s["status"], "failed");
  const std::string reason = s["failure"]["reason"].get<std::string>();
  EXPECT_NE(reason.find("fdi_"), std::string::npos) << reason;
  EXPECT_NE(reason.find("failed"), std::string::npos) << reason;
  EXPECT_LT(s["failure"]["t_s"].get<double>(), 60.0);  // stopped at the failure, not at 300 s
  for (const char* f :
       {"trajectory.csv", "fdi_gyro.csv", "fdi_accel.csv", "navigation.csv", "events.csv"}) {
    ExpectWholeRows(out + "/" + f);
    EXPECT_LE(fs::file_size(out + "/" + f), 1u << 20) << f;
  }
  const std::string kml = Read(out + "/trajectory.kml");
  EXPECT_NE(kml.rfind("</kml>\n"), std::string::npos);
  EXPECT_FALSE(fs::exists(out + "/summary.json.tmp"));
  fs::remove_all(out);
}

}  // namespace
