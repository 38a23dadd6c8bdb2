// Checkpoint files (layout in checkpoint.hpp): one field list per block, used both to write and
// to read, so the two directions cannot drift apart.
#include "fvpm/checkpoint.hpp"

#include <algorithm>
#include <bit>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>
#include <type_traits>

#include <fmt/format.h>

#include "fvpm/input_file.hpp"
#include "fvpm/output.hpp"
#include "fvpm/scene.hpp"

namespace fvpm {
namespace {

static_assert(std::endian::native == std::endian::little, "checkpoint fields are copied as little-endian bytes");
static_assert(sizeof(ParticleState) == 8 * sizeof(std::vector<double>),
              "a new ParticleState member must be added to the PART or BODY block");

constexpr std::string_view magic{"FVPMCKPT", 8};
constexpr std::size_t size_at = 12, header_bytes = 20, checksum_bytes = 8;

// Appends fields to the file image. Integers of any C++ type are stored as i64.
struct Writer {
  std::string bytes;
  template <class T>
  void raw(const T& v) {
    bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void operator()(const T& v) {
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::uint64_t>) raw(v);
    else if constexpr (std::is_same_v<T, bool>) raw(static_cast<std::uint8_t>(v));
    else if constexpr (std::is_integral_v<T> || std::is_enum_v<T>) raw(static_cast<std::int64_t>(v));
    else static_assert(sizeof(T) == 0, "no checkpoint encoding for this type");
  }
  void operator()(const Vec2& v) { raw(v.x()), raw(v.y()); }
  void operator()(const std::string& s) { raw(std::uint64_t{s.size()}), bytes += s; }
  void operator()(const std::vector<double>& v) {
    raw(std::uint64_t{v.size()});
    bytes.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(double));
  }
  template <class T, class Fields>
  void sequence(const std::vector<T>& v, Fields fields) {
    raw(std::uint64_t{v.size()});
    for (const T& item : v) fields(*this, item);
  }
};

// Reads fields back from one block's payload; every read is bounds-checked, so a damaged length
// is an error message and never a huge allocation or a read past the end.
struct Reader {
  std::string_view rest;
  std::string where;  // "FILE: block 'PART'"

  [[noreturn]] void fail(const std::string& why) const { throw CheckpointError(fmt::format("{}: {}", where, why)); }
  std::string_view take(std::size_t n) {
    if (rest.size() < n) fail(fmt::format("ends early ({} bytes left, {} needed)", rest.size(), n));
    const std::string_view out = rest.substr(0, n);
    rest.remove_prefix(n);
    return out;
  }
  template <class T>
  void raw(T& v) {
    std::memcpy(&v, take(sizeof v).data(), sizeof v);
  }
  // A count of items of at least item_bytes each, checked against the bytes left.
  std::uint64_t count(std::size_t item_bytes) {
    std::uint64_t n = 0;
    raw(n);
    if (n > rest.size() / item_bytes) fail(fmt::format("count {} does not fit in the {} bytes left", n, rest.size()));
    return n;
  }
  template <class T>
  void operator()(T& v) {
    if constexpr (std::is_same_v<T, double> || std::is_same_v<T, std::uint64_t>) raw(v);
    else if constexpr (std::is_same_v<T, bool>) v = boolean();
    else if constexpr (std::is_enum_v<T>) v = static_cast<T>(integer(0, std::numeric_limits<int>::max()));
    else if constexpr (std::is_integral_v<T>)
      v = static_cast<T>(integer(std::numeric_limits<T>::min(), std::numeric_limits<T>::max()));
    else static_assert(sizeof(T) == 0, "no checkpoint encoding for this type");
  }
  bool boolean() {
    std::uint8_t b = 0;
    raw(b);
    if (b > 1) fail(fmt::format("bool stored as {}", b));
    return b == 1;
  }
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    std::int64_t i = 0;
    raw(i);
    if (i < lo || i > hi) fail(fmt::format("integer {} out of range [{}, {}]", i, lo, hi));
    return i;
  }
  void operator()(Vec2& v) { raw(v.x()), raw(v.y()); }
  void operator()(std::string& s) { s = take(count(1)); }
  void operator()(std::vector<double>& v) {
    v.resize(count(sizeof(double)));
    const std::string_view raw_bytes = take(v.size() * sizeof(double));
    if (!v.empty()) std::memcpy(v.data(), raw_bytes.data(), raw_bytes.size());  // memcpy of null is UB
  }
  template <class T, class Fields>
  void sequence(std::vector<T>& v, Fields fields) {
    v.resize(count(1));
    for (T& item : v) fields(*this, item);
  }
};

// A file's contents: the run state and the hash of the scene it belongs to (const when writing).
template <class State, class Hash>
struct Contents {
  Hash& scene_hash;
  State& run;
};
using Out = Contents<const RunState, const std::uint64_t>;
using In = Contents<RunState, std::uint64_t>;

// Field lists: io is a Writer or a Reader, the record const or not. Every member of the record:
// a member added to HistoryRow or Diagnostics must be added here too.
constexpr auto diagnostics_fields = [](auto& io, auto& d) {
  io(d.mass), io(d.KE), io(d.max_speed), io(d.Mach_max), io(d.area), io(d.R_drop), io(d.p_mean);
  io(d.n_free_surface), io(d.centroid), io(d.momentum), io(d.angular_momentum);
  io(d.K_star), io(d.D_moment), io(d.V_drift), io(d.min_wall_distance);
};
constexpr auto history_row_fields = [](auto& io, auto& h) {
  io(h.t), io(h.dt), io(h.wall), io(h.limiter);
  diagnostics_fields(io, h.d);
  io(h.body_centre), io(h.body_velocity), io(h.body_force), io(h.body_contacts), io(h.probe);
};

constexpr auto run_block = [](auto& io, auto& c) {
  io(c.scene_hash), io(c.run.step), io(c.run.t), io(c.run.dt_first), io(c.run.wall_seconds);
  io(c.run.next_snapshot);
};
constexpr auto particle_block = [](auto& io, auto& c) {
  auto& s = c.run.s;
  io(s.x), io(s.y), io(s.m), io(s.px), io(s.py), io(s.R), io(s.V_evolved);
};
constexpr auto body_block = [](auto& io, auto& c) { io(c.run.s.body); };
constexpr auto neighbour_block = [](auto& io, auto& c) {
  io(c.run.x_built), io(c.run.y_built);
  io.sequence(c.run.ghosts.src, [](auto& io2, auto& k) { io2(k); });
  io.sequence(c.run.ghosts.across, [](auto& io2, auto& r) { io2(r); });
};
constexpr auto history_block = [](auto& io, auto& c) { io.sequence(c.run.history, history_row_fields); };
constexpr auto snapshot_block = [](auto& io, auto& c) {
  io.sequence(c.run.snapshots, [](auto& io2, auto& snap) { io2(snap.first), io2(snap.second); });
};
constexpr auto probe_block = [](auto& io, auto& c) {
  io.sequence(c.run.probes, [](auto& io2, auto& p) { io2(p.name), io2(p.values); });
};

struct Block {
  std::string_view tag;  // 4 ASCII characters
  void (*write)(Writer&, const Out&);
  void (*read)(Reader&, In&);
};

template <class Fields>
constexpr Block block(std::string_view tag, Fields) {
  if (tag.size() != 4) throw std::logic_error("checkpoint block tags are 4 characters");  // compile-time error
  return {tag, [](Writer& w, const Out& c) { Fields{}(w, c); }, [](Reader& r, In& c) { Fields{}(r, c); }};
}

// The file's blocks, in writing order. A new block is one line here (plus its field list); the
// version stays, since an older reader refuses the unknown tag by name.
constexpr Block blocks[] = {
    block("RUN ", run_block),
    block("PART", particle_block),
    block("HIST", history_block),
    block("SNAP", snapshot_block),
    block("BODY", body_block),
    block("NBRS", neighbour_block),
    block("PROB", probe_block),
};

template <class T>
T load(std::string_view bytes, std::size_t at) {
  T v;
  std::memcpy(&v, bytes.data() + at, sizeof v);
  return v;
}

void store_u64(std::string& bytes, std::size_t at, std::uint64_t v) { std::memcpy(bytes.data() + at, &v, sizeof v); }

// Magic, version, size and checksum, in that order, so each damage gets its own message.
void check_envelope(std::string_view b, const Reader& file) {
  if (b.size() < magic.size() || b.substr(0, magic.size()) != magic)
    file.fail("not an fvpm checkpoint (no FVPMCKPT magic at the start)");
  if (b.size() < header_bytes + checksum_bytes) file.fail(fmt::format("truncated checkpoint ({} bytes)", b.size()));
  const auto version = load<std::uint32_t>(b, magic.size());
  if (version != checkpoint_format_version)
    file.fail(fmt::format("checkpoint format version {}; this fvpm reads version {}", version,
                          checkpoint_format_version));
  const auto size = load<std::uint64_t>(b, size_at);
  if (b.size() < size) file.fail(fmt::format("truncated checkpoint: {} of {} bytes", b.size(), size));
  if (b.size() > size || size < header_bytes + checksum_bytes)
    file.fail(fmt::format("damaged checkpoint: {} bytes, header says {}", b.size(), size));
  if (load<std::uint64_t>(b, size - checksum_bytes) != fnv1a64(b.substr(0, size - checksum_bytes)))
    file.fail("checkpoint checksum mismatch: the file is damaged");
}

std::string known_tags() {
  std::string out;
  for (const Block& b : blocks) out += fmt::format("{}'{}'", out.empty() ? "" : ", ", b.tag);
  return out;
}

const Block& find_block(std::string_view tag, const Reader& file) {
  for (const Block& b : blocks)
    if (b.tag == tag) return b;
  file.fail(fmt::format("unknown checkpoint block '{}' (written by a newer fvpm?); this one reads {}", tag,
                        known_tags()));
}

void read_blocks(Reader& file, In& contents) {
  bool seen[std::size(blocks)] = {};
  while (!file.rest.empty()) {
    const std::string_view tag = file.take(4);
    const Block& b = find_block(tag, file);
    bool& was_seen = seen[&b - blocks];
    if (was_seen) file.fail(fmt::format("checkpoint block '{}' appears twice", tag));
    was_seen = true;
    Reader payload{{}, fmt::format("{}: checkpoint block '{}'", file.where, tag)};
    payload.rest = file.take(file.count(1));
    b.read(payload, contents);
    if (!payload.rest.empty()) payload.fail(fmt::format("{} bytes left unread", payload.rest.size()));
  }
  for (const Block& b : blocks)
    if (!seen[&b - blocks]) file.fail(fmt::format("checkpoint has no block '{}'", b.tag));
}

void check_particles(const ParticleState& s, const Reader& file) {
  const std::size_t n = s.x.size();
  for (const auto* v : {&s.y, &s.m, &s.px, &s.py, &s.R, &s.V_evolved})
    if (v->size() != n) file.fail(fmt::format("particle vectors of {} and {} entries", n, v->size()));
  if (n == 0) file.fail("checkpoint holds no particles");
}

// The state a step starts from must be a possible one: a valid checksum only says the bytes are
// as written. History rows may hold NaN (an undefined diagnostic) and are not checked.
void check_finite_state(const RunState& rs, const Reader& file) {
  auto finite = [&](double v, const char* name) {
    if (!std::isfinite(v)) file.fail(fmt::format("{} = {}: must be finite", name, v));
  };
  finite(rs.t, "t");
  finite(rs.wall_seconds, "wall_seconds");
  if (!(rs.t >= 0)) file.fail(fmt::format("t = {}: must be >= 0", rs.t));
  finite(rs.dt_first, "dt_first");
  // A probe's state may be infinite (the Rayleigh period without surface tension), never NaN.
  for (const ProbeState& p : rs.probes)
    for (std::size_t i = 0; i < p.values.size(); ++i)
      if (std::isnan(p.values[i])) file.fail(fmt::format("probe '{}' state[{}] = nan: must be a number", p.name, i));
  const ParticleState& s = rs.s;
  const std::pair<const std::vector<double>*, const char*> fields[] = {
      {&s.x, "x"}, {&s.y, "y"}, {&s.m, "m"}, {&s.px, "px"}, {&s.py, "py"}, {&s.R, "R"}, {&s.V_evolved, "V_evolved"},
      {&s.body, "body"}, {&rs.x_built, "x_built"}, {&rs.y_built, "y_built"}};
  for (const auto& [v, name] : fields)
    for (std::size_t i = 0; i < v->size(); ++i)
      if (!std::isfinite((*v)[i])) file.fail(fmt::format("{}[{}] = {}: must be finite", name, i, (*v)[i]));
  for (std::size_t i = 0; i < s.x.size(); ++i)
    if (!(s.m[i] > 0) || !(s.R[i] > 0))
      file.fail(fmt::format("particle {}: m = {}, R = {}: must be > 0", i, s.m[i], s.R[i]));
}

// The last list build: none yet, or the n real particles' positions then plus one per ghost.
void check_neighbour_build(const RunState& rs, const Reader& file) {
  const std::size_t n = rs.s.x.size(), built = rs.x_built.size();
  const MirrorGhosts& g = rs.ghosts;
  if (rs.y_built.size() != built || (built != 0 && built != n + g.size()))
    file.fail(fmt::format("neighbour build of {} / {} positions for {} particles and {} ghosts", built,
                          rs.y_built.size(), n, g.size()));
  if (g.across.size() != g.size())
    file.fail(fmt::format("{} ghost sources and {} ghost reflections", g.size(), g.across.size()));
  for (int k : g.src)
    if (k < 0 || static_cast<std::size_t>(k) >= n) file.fail(fmt::format("ghost source {} out of range", k));
  for (Reflection r : g.across)
    if (r < across_x || r > (across_x | across_y)) file.fail(fmt::format("ghost reflection {} out of range", r));
}

}  // namespace

std::string encode_checkpoint(const RunState& state, std::uint64_t scene_hash) {
  Writer w;
  w.bytes = magic;
  w.raw(checkpoint_format_version);
  w.raw(std::uint64_t{0});  // file size: known at the end
  const Out contents{scene_hash, state};
  for (const Block& b : blocks) {
    w.bytes += b.tag;
    const std::size_t length_at = w.bytes.size();
    w.raw(std::uint64_t{0});
    b.write(w, contents);
    store_u64(w.bytes, length_at, w.bytes.size() - length_at - sizeof(std::uint64_t));
  }
  store_u64(w.bytes, size_at, w.bytes.size() + checksum_bytes);
  w.raw(fnv1a64(w.bytes));
  return std::move(w.bytes);
}

Checkpoint decode_checkpoint(std::string_view bytes, const std::string& source) {
  Reader file{bytes, source};
  check_envelope(bytes, file);
  file.rest = bytes.substr(header_bytes, bytes.size() - header_bytes - checksum_bytes);
  Checkpoint c;
  In contents{c.scene_hash, c.run};
  read_blocks(file, contents);
  check_particles(c.run.s, file);
  check_finite_state(c.run, file);
  check_neighbour_build(c.run, file);
  return c;
}

void write_checkpoint(const std::filesystem::path& path, const RunState& state, std::uint64_t scene_hash) {
  write_file_atomic(path, encode_checkpoint(state, scene_hash));
}

Checkpoint load_checkpoint(const std::filesystem::path& path) {
  // Read whole: no larger than the machine's memory can hold.
  const std::uintmax_t memory = physical_memory_bytes();
  const std::uintmax_t limit = memory > 0 ? std::min(checkpoint_file_limit, memory / 2) : checkpoint_file_limit;
  return decode_checkpoint(read_input_file(path, limit, "checkpoint"), path.string());
}

RunState read_checkpoint(const std::filesystem::path& path, std::uint64_t scene_hash) {
  Checkpoint c = load_checkpoint(path);
  if (c.scene_hash != scene_hash)
    throw CheckpointError(fmt::format("{}: checkpoint of scene {}, not of this scene {} (a restart needs the same "
                                      "resolved scene; see `fvpm check`)",
                                      path.string(), hash_hex(c.scene_hash), hash_hex(scene_hash)));
  return std::move(c.run);
}

}  // namespace fvpm
