// Scene files: reading a TOML scene and --set overrides through the key table (scene_keys.cpp),
// writing the resolved scene back, and its hash.
#include "fvpm/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <toml++/toml.h>

#include "fvpm/input_file.hpp"
#include "scene_keys.hpp"

namespace fvpm {

using namespace scene_detail;

namespace {

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

Input from_toml(const toml::node& n) {
  if (auto f = n.as_floating_point()) return {f->get(), toml_double(f->get())};  // 50.0 stays 50.0
  if (auto i = n.as_integer()) return {i->get(), std::to_string(i->get())};
  if (auto b = n.as_boolean()) return {b->get(), b->get() ? "true" : "false"};
  if (auto s = n.as_string()) return {s->get(), toml_quote(s->get())};
  if (n.is_table()) return {std::monostate{}, "<table>"};
  if (n.is_array()) return {std::monostate{}, "<array>"};
  return {std::monostate{}, "<date/time>"};
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

std::string at_line(const std::string& source, const toml::node& n) {
  const auto line = n.source().begin.line;
  return line ? fmt::format("{}:{}", source, line) : source;
}

void read_wall(const toml::table& t, std::size_t index, Scene::WallSpec& w, const std::string& source) {
  for (auto&& [k, node] : t) {
    const std::string name(k.str());
    const std::string key = fmt::format("{}.{}.{}", wall_section, index, name);
    const auto* b = find(wall_bindings(), name);
    if (!b)
      throw SceneError(fmt::format("{}: unknown key '{}' in [[{}]] {}", at_line(source, node), key,
                                   wall_section, known_list(keys_of(wall_section), name)));
    store(b->ref(w), from_toml(node), b->allowed, b->units, at_line(source, node), key);
  }
}

void read_walls(const toml::node& node, const std::string& where, Scene& s, const std::string& source) {
  if (!node.is_array_of_tables())
    fail(where, wall_section, from_toml(node).shown, "must be an array of tables [[wall]]", "");
  const auto& arr = *node.as_array();
  for (std::size_t idx = 0; idx < arr.size(); ++idx) {
    Scene::WallSpec w;
    read_wall(*arr[idx].as_table(), idx, w, source);
    s.walls.push_back(w);
  }
}

void read_section(const toml::node& node, const std::string& sec, const std::string& where, Scene& s,
                  const std::string& source) {
  if (!node.is_table()) fail(where, sec, from_toml(node).shown, "must be a section [" + sec + "]", "");
  for (auto&& [kk, vn] : *node.as_table()) {
    const std::string name(kk.str());
    const std::string key = sec + "." + name;
    const auto* b = find(scene_bindings(), key);
    if (!b)
      throw SceneError(fmt::format("{}: unknown key '{}' in [{}] {}", at_line(source, vn), key, sec,
                                   known_list(keys_of(sec), name)));
    store(b->ref(s), from_toml(vn), b->allowed, b->units, at_line(source, vn), key);
  }
}

// [probe.NAME] tables: a section's presence enables its probe, then its keys are read (an
// `enabled = false` among them turns it off again).
void read_probes(const toml::node& node, const std::string& where, Scene& s, const std::string& source) {
  if (!node.is_table()) fail(where, probe_section, from_toml(node).shown, "must be sections [probe.NAME]", "");
  for (auto&& [k, sub] : *node.as_table()) {
    const std::string name(k.str());
    const std::string sec = std::string(probe_section) + "." + name;
    const auto* on = find(scene_bindings(), sec + ".enabled");
    if (!on)
      throw SceneError(fmt::format("{}: unknown probe '[{}]' {}", at_line(source, sub), sec,
                                   known_list(probe_names(), name)));
    if (sub.is_table()) *std::get<bool*>(on->ref(s)) = true;
    read_section(sub, sec, at_line(source, sub), s, source);
  }
}

void read_scene(const toml::table& root, Scene& s, const std::string& source) {
  const auto secs = top_level_sections();
  for (auto&& [k, node] : root) {
    const std::string sec(k.str());
    const std::string where = at_line(source, node);
    if (std::find(secs.begin(), secs.end(), sec) == secs.end())
      throw SceneError(fmt::format("{}: unknown {} '{}' {}", where, node.is_table() ? "section" : "top-level key",
                                   sec, known_list(secs, sec)));
    if (sec == wall_section) read_walls(node, where, s, source);
    else if (sec == probe_section) read_probes(node, where, s, source);
    else read_section(node, sec, where, s, source);
  }
}

void write_line(std::string& out, const std::string& name, const std::string& value, const char* help,
                const char* units, const Ref& r) {
  out += fmt::format("{} = {}  # {}", name, value, help);
  // Numbers always carry units ("-" if dimensionless); strings and bools have none.
  const bool number = std::holds_alternative<double*>(r) || std::holds_alternative<int*>(r) ||
                      std::holds_alternative<long*>(r) || std::holds_alternative<unsigned*>(r);
  if (number) out += fmt::format(" [{}]", *units ? units : "-");
  out += "\n";
}

}  // namespace

// ---- public ----

std::string Scene::to_toml() const {
  Scene s = *this;  // the bindings hand out mutable references; read them from a copy
  std::string out = "# fvpm scene, resolved: every key, defaults included\n";
  std::string current;
  for (const auto& b : scene_bindings()) {
    const char* dot = std::strrchr(b.key, '.');
    const std::string sec = section_of(b.key);
    if (sec != current) {
      out += fmt::format("{}[{}]\n", current.empty() ? "" : "\n", sec);
      current = sec;
    }
    const Ref r = b.ref(s);
    write_line(out, dot + 1, field_text(r), b.help, b.units, r);
  }
  for (auto& w : s.walls) {
    out += fmt::format("\n[[{}]]\n", wall_section);
    for (const auto& b : wall_bindings()) {
      const Ref r = b.ref(w);
      write_line(out, b.key, field_text(r), b.help, b.units, r);
    }
  }
  return out;
}

// The thread count is hashed as its default: it changes no number (every reduction has a fixed
// order), so a checkpoint can continue on another number of cores.
std::uint64_t Scene::scene_hash() const {
  Scene hashed = *this;
  hashed.run.threads = Scene{}.run.threads;
  return fnv1a64(hashed.to_toml());
}

bool Scene::operator==(const Scene& o) const {
  return run == o.run && fluid == o.fluid && kernel == o.kernel && transport == o.transport && ausm == o.ausm &&
         drop == o.drop && initial == o.initial && gravity == o.gravity && body == o.body && symmetry == o.symmetry &&
         walls == o.walls && output == o.output && probe == o.probe;
}

namespace {

constexpr const char* override_source = "--set";

// wall.N.name=value; N may be the scene's wall count, which adds a wall.
void apply_wall_override(Scene& s, const std::string& key, const std::string& text) {
  const std::string source = override_source;
  const std::string prefix = std::string(wall_section) + ".";
  const auto dot = key.find('.', prefix.size());
  const std::string idx_text = key.substr(prefix.size(), dot == std::string::npos ? dot : dot - prefix.size());
  std::size_t idx = 0;
  auto res = std::from_chars(idx_text.data(), idx_text.data() + idx_text.size(), idx);
  if (dot == std::string::npos || idx_text.empty() || res.ec != std::errc() ||
      res.ptr != idx_text.data() + idx_text.size())
    throw SceneError(fmt::format("{}: key '{}': wall keys are written wall.N.<key>, N = 0, 1, ...", source, key));
  if (idx > s.walls.size())
    throw SceneError(fmt::format("{}: key '{}': wall index {} out of range (the scene has {} walls; index {} adds one)",
                                 source, key, idx, s.walls.size(), s.walls.size()));
  const std::string name = key.substr(dot + 1);
  const auto* b = find(wall_bindings(), name);
  if (!b)
    throw SceneError(fmt::format("{}: unknown key '{}' in [[{}]] {}", source, key, wall_section,
                                 known_list(keys_of(wall_section), name)));
  Scene::WallSpec w = idx < s.walls.size() ? s.walls[idx] : Scene::WallSpec{};
  store(b->ref(w), from_text(b->ref(w), text), b->allowed, b->units, source, key);
  if (idx < s.walls.size()) s.walls[idx] = w;
  else s.walls.push_back(w);
}

[[noreturn]] void unknown_override_key(const std::string& key) {
  const std::string source = override_source;
  const auto secs = sections();
  const auto dot = key.rfind('.');
  const std::string sec = key.substr(0, dot);
  if (dot == std::string::npos || std::find(secs.begin(), secs.end(), sec) == secs.end())
    throw SceneError(fmt::format("{}: unknown section in key '{}' {}", source, key, known_list(secs, sec)));
  throw SceneError(fmt::format("{}: unknown key '{}' in [{}] {}", source, key, sec,
                               known_list(keys_of(sec), key.substr(dot + 1))));
}

// Scene files are ASCII. toml++ 3.3 (Debian 12) reaches undefined behaviour on some non-ASCII
// input instead of reporting an error (verification/cli/bad_scenes/non_ascii.toml is a minimal
// such input), so such bytes are refused before the parser sees them.
void require_ascii(const std::string& text, const std::string& source_name) {
  int line = 1, col = 1;
  for (unsigned char c : text) {
    if (c >= 0x80 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t'))
      throw SceneError(fmt::format("{}:{}:{}: byte 0x{:02x}: scene files must be plain ASCII text", source_name, line,
                                   col, static_cast<unsigned>(c)));
    if (c == '\n') { ++line; col = 1; } else { ++col; }
  }
}

}  // namespace

void apply_override(Scene& s, const std::string& key_eq_value) {
  const auto eq = key_eq_value.find('=');
  if (eq == std::string::npos)
    throw SceneError(fmt::format("{}: '{}' is not key=value", override_source, key_eq_value));
  const std::string key = trim(std::string_view(key_eq_value).substr(0, eq));
  const std::string text = trim(std::string_view(key_eq_value).substr(eq + 1));
  if (key.rfind(std::string(wall_section) + ".", 0) == 0) return apply_wall_override(s, key, text);
  const auto* b = find(scene_bindings(), key);
  if (!b) unknown_override_key(key);
  const Ref r = b->ref(s);
  store(r, from_text(r, text), b->allowed, b->units, override_source, key);
}

Scene parse_scene(const std::string& toml_text, const std::string& source_name,
                  const std::vector<std::string>& overrides) {
  Scene s;
  s.source = source_name;
  require_ascii(toml_text, source_name);
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    const auto& b = e.source().begin;
    throw SceneError(one_line(fmt::format("{}:{}:{}: TOML syntax error: {}", source_name, b.line, b.column,
                                          e.description())));
  }
  read_scene(root, s, source_name);
  for (const auto& o : overrides) apply_override(s, o);
  validate_scene(s);
  return s;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scene(read_input_file(path, scene_file_limit, "scene file"), path, overrides);
}

std::uint64_t fnv1a64(std::string_view text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

std::string hash_hex(std::uint64_t h) { return fmt::format("{:016x}", h); }

}  // namespace fvpm
