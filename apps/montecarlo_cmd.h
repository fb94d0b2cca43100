// `rocketsim montecarlo CAMPAIGN [--runs N] [--jobs J] [--out DIR] [--resume]`.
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

}  // namespace rocketsim::apps
