#pragma once
// Every command reports a failure the same way: one line on stderr, and the exit code of its class
// (fvpm/errors.hpp; docs/outputs.md, "Exit codes").
#include <string_view>

// Call inside a catch block: reports the exception being handled and returns its exit code.
// `command` names the subcommand ("run"); `subject` (the scene or cloud path) prefixes the
// messages that do not name their file themselves (geometry and instability).
int report_failure(std::string_view command, std::string_view subject) noexcept;
