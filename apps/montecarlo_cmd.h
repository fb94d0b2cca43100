// `rocketsim montecarlo CAMPAIGN [--runs N] [--jobs J] [--out DIR] [--resume]`, and the
// campaign table of a directory it wrote.
#pragma once

#include <string>

namespace rocketsim::apps {

struct MonteCarloOptions {
  std::string campaign;
  long runs = 0;        // 0: the campaign's
  int jobs = 0;         // 0: all cores
  std::string out_dir;  // "": runs/<campaign name>
  bool resume = false;
  int* argc = nullptr;  // for MPI
  char*** argv = nullptr;
};

// Returns the exit status: 0 ok, 2 bad input (nothing written), 3 runtime failure.
int RunMonteCarlo(const MonteCarloOptions& o);

// Prints to stdout the table `rocketsim montecarlo` printed for the campaign directory `dir`,
// from its summary.json (`rocketsim plot` on a campaign directory). Returns false, with a
// message on stderr, when the directory has no readable summary.json.
bool PrintCampaignTable(const std::string& dir);

}  // namespace rocketsim::apps
