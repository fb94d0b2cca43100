// `rocketsim fdi design`: detectability and isolability of a sensor layout (fdi/design.h).
// `rocketsim fdi replay`: the FDI on recorded sensor samples (replay/replay.h).
#pragma once

#include <string>
#include <vector>

namespace rocketsim::apps {

struct FdiDesignOptions {
  std::string axes = "dodecahedron";  // or a file: one axis "x y z" (or x,y,z) per line
  int sensors = 0;                    // 0: all the axes; else the first n
  double noise_sigma = 0.0;           // per sample, in the unit the steps are wanted in
  double pfa = 1e-6;
  double pd = 0.5;
  int max_isolations = 2;
  int samples = 20000;
  std::string json_path;  // "" : none
};

// Prints the table; exit status 0, or 2 on bad input (file:line and the rule on stderr).
int FdiDesign(const FdiDesignOptions& o);

struct FdiReplayOptions {
  std::string data;               // DATA.csv
  std::string config;             // replay configuration or scenario
  std::vector<std::string> sets;  // --set key.path=value on the configuration
  std::string out_dir;            // "" : runs/replay_<config name>/
  bool quiet = false;
};

// Exit status 0; 2 on bad input (nothing written); 3 when the FDI fails on the data (rows
// so far kept, summary.json "failed") or the output cannot be written.
int FdiReplay(const FdiReplayOptions& o);

}  // namespace rocketsim::apps
