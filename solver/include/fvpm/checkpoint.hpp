#pragma once
// Checkpoint/restart: the run loop's state between two steps, in a versioned binary file, so a
// run stopped at step N (wall-time limit, signal, --checkpoint-every) and restarted computes the
// remaining steps bit for bit as if it had never stopped.
//
// File layout (all numbers little-endian; doubles as their IEEE-754 bits):
//   magic    8 bytes  "FVPMCKPT"
//   version  u32      checkpoint_format_version
//   size     u64      length of the whole file in bytes, checksum included (finds truncation)
//   blocks   ...      each: tag (4 ASCII bytes), payload length (u64), payload
//   checksum u64      FNV-1a 64 of every byte before it
// Blocks of version 3 (payload fields in order; integers as i64, bools as u8, vectors and strings
// as a u64 count then the items):
//   "RUN "  scene hash (u64), step, t, dt_first, wall_seconds, next_snapshot
//   "PART"  the ParticleState vectors x, y, m, px, py, R, V_evolved
//   "HIST"  the history rows so far (HistoryRow with its Diagnostics and probe values, field by field)
//   "SNAP"  the snapshots written so far: (t, file name) pairs, for run.pvd
//   "BODY"  ParticleState::body (centre and velocity of every disc)
//   "NBRS"  the last neighbour-list build: the positions it was built from (mirror ghosts
//           included), the ghosts' sources and the lines each is reflected across
//           (StageWork::x_built, y_built, ghosts; version 3 added the reflections)
//   "PROB"  each enabled probe's state (probe.hpp, Probe::saved): its name, then its values
//           (the Rayleigh period, the float/sink watch's deepest centre depth so far)
// Every block must appear exactly once; a reader refuses unknown and missing blocks by name, so a
// block added later (say rigid bodies) is refused clearly by an older fvpm. Adding a block is one
// line in the block table of checkpoint.cpp plus its field list and a RunState member. Bump the
// version when the meaning or layout of an existing block changes.
//
// The neighbour list itself is rebuilt on restart from the NBRS positions, so it is the list the
// run had. On a symmetry line it matters which ghosts exist (chosen from a band at each build): a
// ghost's circle sweep takes its area vectors with a real neighbour as differences of running
// sums around the whole circle, and a ghost-ghost overlap near the band's edge changes those
// sums at round-off (measured: a half-bath impact restarted with ghosts chosen afresh drifts by
// 1e-18 from its next list build on). A skin pair adds no interval to a sweep. Not stored,
// because it is recomputed exactly: the stage geometry and primitives (from the state at the
// start of every step), the solids (from the scene and the BODY block), the hydrostatic datum
// (from the scene's initial particles).
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "fvpm/errors.hpp"
#include "fvpm/run_state.hpp"

namespace fvpm {

constexpr std::uint32_t checkpoint_format_version = 3;

// A checkpoint that cannot be used: one line naming the file and what is wrong with it.
struct CheckpointError : InputError {
  using InputError::InputError;
};

// A checkpoint file's contents.
struct Checkpoint {
  std::uint64_t scene_hash = 0;  // Scene::scene_hash() of the run that wrote it
  RunState run;
};

// The file's bytes, and back. decode checks magic, version, size, checksum and the blocks; it
// throws CheckpointError naming `source`.
std::string encode_checkpoint(const RunState& state, std::uint64_t scene_hash);
Checkpoint decode_checkpoint(std::string_view bytes, const std::string& source);

// Atomic (temporary name, then rename): a crash leaves the previous checkpoint intact.
void write_checkpoint(const std::filesystem::path& path, const RunState& state, std::uint64_t scene_hash);
// Reads and decodes; throws CheckpointError when the file cannot be read or is refused.
Checkpoint load_checkpoint(const std::filesystem::path& path);
// load_checkpoint, and refuses a checkpoint of another scene than `scene_hash`.
RunState read_checkpoint(const std::filesystem::path& path, std::uint64_t scene_hash);

}  // namespace fvpm
