#pragma once
// The scene's key table (scene_keys.cpp) and the value handling every key shares
// (scene_values.cpp): one binding per key drives parsing, overrides, validation, writing and the
// key reference, so a key's range, units and help live in exactly one place. Internal to the
// scene files (scene.cpp, scene_validate.cpp).
#include <cstdint>
#include <limits>
#include <string>
#include <variant>
#include <vector>

#include "fvpm/scene.hpp"

namespace fvpm::scene_detail {

constexpr double inf = std::numeric_limits<double>::infinity();

// The field a key writes; the pointer type is the key's kind.
using Ref = std::variant<double*, int*, long*, unsigned*, bool*, std::string*>;

// Allowed values: an interval (numbers) or a list of choices (strings, or integers as text).
struct Allowed {
  double lo = -inf, hi = inf;
  bool lo_open = false, hi_open = false;
  std::vector<std::string> choices;
};

template <class Owner>
struct Binding {
  const char* key;        // "fluid.mu" (scene) or "theta_e" (wall, written wall.N.theta_e)
  Ref (*ref)(Owner&);
  Allowed allowed;
  const char* units;      // "" = dimensionless or not a quantity
  const char* help;
};

// One line per key, in the order of to_toml().
const std::vector<Binding<Scene>>& scene_bindings();
// [[wall]] entries; keys are written wall.N.<key>.
const std::vector<Binding<Scene::WallSpec>>& wall_bindings();
inline constexpr const char* wall_section = "wall";

// [probe.NAME] sections: a table of tables under "probe".
inline constexpr const char* probe_section = "probe";

// A key's section: all before its last '.' ("probe.rayleigh" of "probe.rayleigh.enabled").
std::string section_of(const char* key);
// The scene's sections in table order, then "wall".
std::vector<std::string> sections();
// The names a scene file has at its top level: the sections, with "probe" for all [probe.NAME].
std::vector<std::string> top_level_sections();
// The NAMEs of the [probe.NAME] sections.
std::vector<std::string> probe_names();
// The key names (without "section.") of one section.
std::vector<std::string> keys_of(const std::string& section);

template <class Owner>
const Binding<Owner>* find(const std::vector<Binding<Owner>>& table, const std::string& key) {
  for (const auto& b : table)
    if (key == b.key) return &b;
  return nullptr;
}

// ---- value text (scene_values.cpp) ----
std::string shortest(double d);
std::string toml_double(double d);
std::string toml_quote(const std::string& s);
std::string kind_name(const Ref& r);
std::string field_text(const Ref& r);
std::string allowed_text(const Allowed& a);

// ---- errors (scene_values.cpp) ----
// Throws SceneError "SOURCE: key 'KEY' = SHOWN: REQUIREMENT [UNITS]".
[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& shown,
                       const std::string& requirement, const std::string& units);
// "(known: a, b, c; did you mean 'b'?)" - typos are the usual cause of an unknown key.
std::string known_list(const std::vector<std::string>& known, const std::string& got);

// ---- a value from the file, the command line or a field, before it is checked against its key ----
struct Input {
  std::variant<std::monostate, double, std::int64_t, bool, std::string> v;
  std::string shown;  // how the value is quoted in messages
};
Input from_field(const Ref& r);
// Command-line text, read as the key's kind; what does not parse is left as a bare string so
// the kind check reports it like a wrong TOML type.
Input from_text(const Ref& r, const std::string& text);
// Checks `in` against the key's kind and allowed values; stores it unless check_only.
void store(const Ref& r, const Input& in, const Allowed& a, const char* units, const std::string& source,
           const std::string& key, bool check_only = false);

}  // namespace fvpm::scene_detail
