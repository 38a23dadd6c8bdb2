#pragma once
// Below this many particles a loop runs on one thread: the fork/join cost of an OpenMP region
// (microseconds idle, milliseconds on a loaded machine) exceeds the work. Results are the same
// either way: every loop writes only its own particle's entries.
namespace fvpm {
constexpr int parallel_min_particles = 2048;
}
