// Small helpers of the campaign tests: scratch paths and files, the command line, CSV rows.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "montecarlo/campaign_summary.h"

namespace rocketsim::testing_util {

// A fresh scratch path (removed if it exists) for this process and tag.
inline std::string ScratchPath(const std::string& tag) {
  const std::filesystem::path p = std::filesystem::path(::testing::TempDir()) /
                                  ("rocketsim_" + std::to_string(::getpid()) + "_" + tag);
  std::filesystem::remove_all(p);
  return p.string();
}

inline std::string ReadText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes `text` to a scratch .yaml file and returns its path.
inline std::string WriteYaml(const std::string& tag, const std::string& text) {
  const std::string p = ScratchPath(tag) + ".yaml";
  std::ofstream(p) << text;
  return p;
}

// The rocketsim command line with `args`; its exit status (output into `log`).
inline int RunRocketsim(const std::string& args, const std::string& log = "/dev/null") {
  const std::string cmd = std::string(ROCKETSIM_BINARY) + " " + args + " > " + log + " 2>&1";
  const int st = std::system(cmd.c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// A CSV (comment lines skipped) as rows of column name -> text.
inline std::vector<std::map<std::string, std::string>> CsvRows(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  std::vector<std::string> head;
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = montecarlo::SplitCsvLine(line);
    if (head.empty()) {
      head = cells;
      continue;
    }
    std::map<std::string, std::string> r;
    for (std::size_t i = 0; i < head.size() && i < cells.size(); ++i) r[head[i]] = cells[i];
    rows.push_back(std::move(r));
  }
  return rows;
}

}  // namespace rocketsim::testing_util
