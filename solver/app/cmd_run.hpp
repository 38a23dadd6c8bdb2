#pragma once
// `fvpm run`: its command-line arguments and exit codes (README, `fvpm run --help`).
#include <string>
#include <vector>

constexpr int exit_walltime = 5;           // stopped before --walltime, checkpoint written
constexpr int exit_signal_base = 128;      // + signal number (130 SIGINT, 143 SIGTERM), checkpoint written

struct RunArgs {
  std::string scene;
  std::vector<std::string> sets;
  std::string out;
  bool quiet = false;
  long checkpoint_every = 0;  // [steps] 0: none
  std::string restart;        // checkpoint file to continue from
  double walltime = 0;        // [s] 0: no limit
};

int cmd_run(const RunArgs& args);
