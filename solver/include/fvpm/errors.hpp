#pragma once
// The failure classes of every fvpm command, one exit code each (docs/outputs.md, "Exit codes").
// A message is one line naming the file, line, key and value it is about.
#include <stdexcept>

namespace fvpm {

enum ExitCode : int {
  exit_ok = 0,
  exit_internal = 1,   // a bug: nothing the user gave should reach it
  exit_bad_input = 2,  // InputError
  exit_io = 3,         // IoError, and memory the machine cannot give
  exit_unstable = 4,   // InstabilityError
  exit_walltime = 5,   // stopped before --walltime, checkpoint written
  exit_signal_base = 128,  // + signal number (130 SIGINT, 143 SIGTERM), checkpoint written
};

// Bad content: a scene, a --set, a command-line value, a CSV or cloud, a checkpoint.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A path that cannot be read or written: missing, not a regular file, a full disk, no permission.
struct IoError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A run that went unstable: one line naming step, time, particle and quantity.
struct InstabilityError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace fvpm
