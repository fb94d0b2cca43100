// The rocketsim binary run as a real process from a scratch directory per test (the Cli
// fixture), and helpers to read what it wrote.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace rocketsim::test {

namespace fs = std::filesystem;

struct Result {
  int status = -1;  // exit status, or -1 when the process did not exit normally
  std::string out, err;
};

inline std::string ReadFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A scratch directory per test, removed afterwards.
class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() /
           ("rocketsim_cli_" + std::to_string(::getpid()) + "_" + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override {
    if (!HasFailure()) fs::remove_all(dir_);
  }

  // Runs the binary with `args` (already shell-quoted where needed), in the scratch dir.
  Result Run(const std::string& args) const {
    const fs::path out = dir_ / "stdout.txt", err = dir_ / "stderr.txt";
    const std::string cmd = "cd '" + dir_.string() + "' && '" + std::string(ROCKETSIM_BINARY) +
                            "' " + args + " >'" + out.string() + "' 2>'" + err.string() +
                            "' </dev/null";
    const int raw = std::system(cmd.c_str());
    Result r;
    r.status = (raw != -1 && WIFEXITED(raw)) ? WEXITSTATUS(raw) : -1;
    r.out = ReadFile(out);
    r.err = ReadFile(err);
    return r;
  }

  fs::path Write(const std::string& name, const std::string& text) const {
    const fs::path p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }

  fs::path dir_;
};

inline std::string Describe(const Result& r) {
  return "exit " + std::to_string(r.status) + "\n--- stdout\n" + r.out + "\n--- stderr\n" + r.err;
}

inline std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

inline std::vector<std::string> Lines(const std::string& s) { return Split(s, '\n'); }

// A run file without its run id line ("# rocketsim run_id=..." first in a CSV, an XML comment
// after the declaration in KML): the one line in which two runs of the same scenario and
// seed differ (their start times).
inline std::string Body(const std::string& text) {
  const std::string csv_mark = "# rocketsim run_id=", kml_mark = "<!-- rocketsim run_id=";
  if (text.rfind(csv_mark, 0) == 0) return text.substr(text.find('\n') + 1);
  const auto k = text.find(kml_mark);
  if (k == std::string::npos) return text;
  return text.substr(0, k) + text.substr(text.find('\n', k) + 1);
}

}  // namespace rocketsim::test
