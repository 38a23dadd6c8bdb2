#pragma once
// `fvpm run`: its command-line arguments and exit codes (README, `fvpm run --help`).
#include <string>
#include <vector>

struct RunArgs {
  std::string scene;
  std::vector<std::string> sets;
  std::string out;
  bool quiet = false;
  long checkpoint_every = 0;  // [steps] 0: none
  std::string restart;        // checkpoint file to continue from
  bool restart_given = false; // --restart was on the command line (an empty value is refused)
  double walltime = 0;        // [s] 0: no limit
};

int cmd_run(const RunArgs& args);
