// Scene files: one binding table drives parsing, overrides, validation, writing and the key
// reference, so a key's range, units and help live in exactly one place.
#include "fvpm/scene.hpp"

#include <algorithm>
#include <charconv>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>
#include <variant>

#include <fmt/format.h>
#include <toml++/toml.h>

namespace fvpm {
namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// The field a key writes; the pointer type is the key's kind.
using Ref = std::variant<double*, int*, long*, unsigned*, bool*, std::string*>;

// Allowed values: an interval (numbers) or a list of choices (strings, or integers as text).
struct Allowed {
  double lo = -inf, hi = inf;
  bool lo_open = false, hi_open = false;
  std::vector<std::string> choices;
};
Allowed any() { return {}; }
Allowed ge(double lo) { return {lo, inf, false, false, {}}; }
Allowed gt(double lo) { return {lo, inf, true, false, {}}; }
Allowed closed(double lo, double hi) { return {lo, hi, false, false, {}}; }
Allowed open_closed(double lo, double hi) { return {lo, hi, true, false, {}}; }
Allowed open(double lo, double hi) { return {lo, hi, true, true, {}}; }
Allowed one_of(std::vector<std::string> c) { return {-inf, inf, false, false, std::move(c)}; }

template <class Owner>
struct Binding {
  const char* key;        // "fluid.mu" (scene) or "theta_e" (wall, written wall.N.theta_e)
  Ref (*ref)(Owner&);
  Allowed allowed;
  const char* units;      // "" = dimensionless or not a quantity
  const char* help;
};

// A capture-less lambda returning the address of a member: the table's only boilerplate.
#define FVPM_FIELD(Owner, member) [](Owner& o) -> Ref { return &o.member; }

// ---- THE BINDING TABLE: one line per key. Order here is the order in to_toml(). ----
const std::vector<Binding<Scene>>& scene_bindings() {
  static const std::vector<Binding<Scene>> table = {
      {"run.name", FVPM_FIELD(Scene, run.name), any(), "", "run name; names the output folder"},
      {"run.t_end", FVPM_FIELD(Scene, run.t_end), gt(0), "s", "end time"},
      {"run.cfl", FVPM_FIELD(Scene, run.cfl), open_closed(0, 1), "", "CFL number of the time step"},
      {"run.rk_stages", FVPM_FIELD(Scene, run.rk_stages), one_of({"2", "3"}), "", "SSP Runge-Kutta stages"},
      {"run.max_steps", FVPM_FIELD(Scene, run.max_steps), ge(1), "", "stop after this many steps"},
      {"run.threads", FVPM_FIELD(Scene, run.threads), closed(0, 4096), "", "OpenMP threads, 0 = OpenMP default"},
      {"fluid.rho0", FVPM_FIELD(Scene, fluid.rho0), gt(0), "kg/m^3", "reference density"},
      {"fluid.c0", FVPM_FIELD(Scene, fluid.c0), gt(0), "m/s", "artificial speed of sound"},
      {"fluid.gamma", FVPM_FIELD(Scene, fluid.gamma), ge(1), "", "Tait equation exponent"},
      {"fluid.mu", FVPM_FIELD(Scene, fluid.mu), ge(0), "Pa s", "dynamic viscosity"},
      {"fluid.sigma", FVPM_FIELD(Scene, fluid.sigma), ge(0), "N/m", "surface tension sigma_lv"},
      {"kernel.R_over_dx", FVPM_FIELD(Scene, kernel.R_over_dx), closed(0.75, 3), "", "support radius / lattice spacing"},
      {"transport.shift_speed", FVPM_FIELD(Scene, transport.shift_speed), ge(0), "m/s", "particle shifting speed scale U_s (delta_u = -U_s R grad C); 0 = Lagrangian transport"},
      {"ausm.M_inf", FVPM_FIELD(Scene, ausm.M_inf), open_closed(0, 1), "", "AUSM+-up reference Mach number"},
      {"ausm.K_p", FVPM_FIELD(Scene, ausm.K_p), closed(0, 1), "", "AUSM+-up pressure diffusion K_p"},
      {"ausm.K_u", FVPM_FIELD(Scene, ausm.K_u), closed(0, 1), "", "AUSM+-up velocity diffusion K_u"},
      {"ausm.sigma_p", FVPM_FIELD(Scene, ausm.sigma_p), closed(0, 1), "", "AUSM+-up pressure diffusion scaling sigma"},
      {"drop.shape", FVPM_FIELD(Scene, drop.shape), one_of({"square", "circle", "rectangle"}), "", "initial fluid shape: square | circle | rectangle (a bath)"},
      {"drop.L", FVPM_FIELD(Scene, drop.L), gt(0), "m", "side of the square, diameter of the circle, width of the rectangle"},
      {"drop.height", FVPM_FIELD(Scene, drop.height), ge(0), "m", "height of the rectangle; 0 = L"},
      {"drop.L_over_dx", FVPM_FIELD(Scene, drop.L_over_dx), closed(4, 2000), "", "lattice spacings across L"},
      {"drop.centre_x", FVPM_FIELD(Scene, drop.centre_x), any(), "m", "drop centre, x"},
      {"drop.centre_y", FVPM_FIELD(Scene, drop.centre_y), any(), "m", "drop centre, y"},
      {"drop.jitter", FVPM_FIELD(Scene, drop.jitter), closed(0, 0.45), "", "random lattice displacement per coordinate, fraction of dx"},
      {"drop.seed", FVPM_FIELD(Scene, drop.seed), any(), "", "random seed of the jitter"},
      {"drop.on_wall", FVPM_FIELD(Scene, drop.on_wall), ge(-1), "", "index of the [[wall]] the drop rests on (lattice at (k+1/2) dx from it, base centred below drop.centre); -1 = free drop"},
      {"drop.coarsen_levels", FVPM_FIELD(Scene, drop.coarsen_levels), closed(0, 5), "", "graded lattice of a drop on a wall: levels of 2x coarsening away from the body's axis; 0 = uniform"},
      {"drop.coarsen_beyond", FVPM_FIELD(Scene, drop.coarsen_beyond), ge(0), "m", "distance from the body's axis (along the wall) beyond which level 1 starts; level k starts at 2^(k-1) times it"},
      {"initial.from", FVPM_FIELD(Scene, initial.from), any(), "", "final.csv of an earlier run to start from; empty = the drop lattice"},
      {"initial.deform", FVPM_FIELD(Scene, initial.deform), one_of({"none", "ellipse"}), "", "map applied about the centroid: none | ellipse (paper eq. 21)"},
      {"initial.e", FVPM_FIELD(Scene, initial.e), open(0, 1), "", "ellipse map parameter e, phi = e pi (paper eq. 21)"},
      {"initial.zero_velocity", FVPM_FIELD(Scene, initial.zero_velocity), any(), "", "start from rest"},
      {"body.radius", FVPM_FIELD(Scene, body.radius), ge(0), "m", "radius of the rigid disc; 0 = no body"},
      {"body.centre_x", FVPM_FIELD(Scene, body.centre_x), any(), "m", "initial centre of the body, x"},
      {"body.centre_y", FVPM_FIELD(Scene, body.centre_y), any(), "m", "initial centre of the body, y"},
      {"body.velocity_x", FVPM_FIELD(Scene, body.velocity_x), any(), "m/s", "initial (or prescribed) body velocity, x"},
      {"body.velocity_y", FVPM_FIELD(Scene, body.velocity_y), any(), "m/s", "initial (or prescribed) body velocity, y"},
      {"body.density", FVPM_FIELD(Scene, body.density), ge(0), "kg/m^3", "body density rho_s; 0 = prescribed motion"},
      {"body.motion", FVPM_FIELD(Scene, body.motion), one_of({"vertical", "free"}), "", "dynamic body: vertical | free translation"},
      {"body.theta_e", FVPM_FIELD(Scene, body.theta_e), open(0, 180), "deg", "equilibrium contact angle on the body"},
      {"body.sink_depth", FVPM_FIELD(Scene, body.sink_depth), ge(0), "m", "float/sink classifier: depth of the body top below the datum that counts as sunk; 0 = off"},
      {"symmetry.enabled", FVPM_FIELD(Scene, symmetry.enabled), any(), "", "model only the side x > symmetry.x of a mirror-symmetric scene (ghost particles mirror it)"},
      {"symmetry.x", FVPM_FIELD(Scene, symmetry.x), any(), "m", "the mirror line x = symmetry.x"},
      {"gravity.g_x", FVPM_FIELD(Scene, gravity.g_x), any(), "m/s^2", "gravity, x"},
      {"gravity.g_y", FVPM_FIELD(Scene, gravity.g_y), any(), "m/s^2", "gravity, y"},
      {"output.history_every", FVPM_FIELD(Scene, output.history_every), ge(1), "steps", "history.csv row every N steps"},
      {"output.snapshots", FVPM_FIELD(Scene, output.snapshots), closed(0, 1000000), "", "number of snapshots, evenly spaced in time"},
      {"output.snapshot_format", FVPM_FIELD(Scene, output.snapshot_format), one_of({"vtp", "csv"}), "", "snapshot files: vtp (ParaView, listed in run.pvd) | csv (x, y, u, v, p, free_surface; body in a # line)"},
      {"output.progress", FVPM_FIELD(Scene, output.progress), any(), "", "print progress to stderr"},
  };
  return table;
}

// [[wall]] entries; keys are written wall.N.<key>.
const std::vector<Binding<Scene::WallSpec>>& wall_bindings() {
  using W = Scene::WallSpec;
  static const std::vector<Binding<W>> table = {
      {"point_x", FVPM_FIELD(W, point_x), any(), "m", "a point on the wall surface, x"},
      {"point_y", FVPM_FIELD(W, point_y), any(), "m", "a point on the wall surface, y"},
      {"normal_x", FVPM_FIELD(W, normal_x), any(), "", "normal into the fluid, x (normalised on use)"},
      {"normal_y", FVPM_FIELD(W, normal_y), any(), "", "normal into the fluid, y (normalised on use)"},
      {"theta_e", FVPM_FIELD(W, theta_e), open(0, 180), "deg", "equilibrium contact angle through the liquid"},
      {"kind", FVPM_FIELD(W, kind), one_of({"no_slip", "free_slip"}), "", "no_slip | free_slip (no shear stress)"},
  };
  return table;
}
#undef FVPM_FIELD

constexpr const char* wall_section = "wall";

// ---- value text ----

// Shortest round-trip digits; fmt keeps integers up to 1e16 in plain notation (1000000, not 1e+06).
std::string shortest(double d) { return fmt::format("{}", d); }

// A TOML float literal: shortest round-trip digits, made a float if they look like an integer.
std::string toml_double(double d) {
  if (std::isnan(d)) return "nan";
  if (std::isinf(d)) return d > 0 ? "inf" : "-inf";
  std::string s = shortest(d);
  if (s.find_first_of(".e") == std::string::npos) s += ".0";
  return s;
}

std::string toml_quote(const std::string& s) {
  std::string out = "\"";
  for (unsigned char c : s) {
    switch (c) {
      case '"': out += "\\\""; break;
      case '\\': out += "\\\\"; break;
      case '\n': out += "\\n"; break;
      case '\t': out += "\\t"; break;
      case '\r': out += "\\r"; break;
      default:
        if (c < 0x20 || c == 0x7f) out += fmt::format("\\u{:04X}", static_cast<unsigned>(c));
        else out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

std::string kind_name(const Ref& r) {
  return std::visit(
      [](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double>) return "real";
        else if constexpr (std::is_same_v<T, bool>) return "bool";
        else if constexpr (std::is_same_v<T, std::string>) return "string";
        else return "integer";
      },
      r);
}

std::string field_text(const Ref& r) {
  return std::visit(
      [](auto* p) -> std::string {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double>) return toml_double(*p);
        else if constexpr (std::is_same_v<T, bool>) return *p ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string>) return toml_quote(*p);
        else return std::to_string(*p);
      },
      r);
}

std::string allowed_text(const Allowed& a) {
  if (!a.choices.empty()) {
    std::string s = "one of ";
    for (std::size_t k = 0; k < a.choices.size(); ++k) s += (k ? ", " : "") + a.choices[k];
    return s;
  }
  const bool has_lo = a.lo > -inf, has_hi = a.hi < inf;
  if (has_lo && has_hi)
    return fmt::format("in {}{}, {}{}", a.lo_open ? '(' : '[', shortest(a.lo), shortest(a.hi),
                       a.hi_open ? ')' : ']');
  if (has_lo) return fmt::format("{} {}", a.lo_open ? ">" : ">=", shortest(a.lo));
  if (has_hi) return fmt::format("{} {}", a.hi_open ? "<" : "<=", shortest(a.hi));
  return "";
}

bool inside(const Allowed& a, double v) {
  if (a.lo_open ? !(v > a.lo) : !(v >= a.lo)) return false;
  if (a.hi_open ? !(v < a.hi) : !(v <= a.hi)) return false;
  return true;
}

// ---- errors ----

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& shown,
                       const std::string& requirement, const std::string& units) {
  std::string msg = fmt::format("{}: key '{}' = {}: {}", source, key, shown, requirement);
  if (!units.empty()) msg += " [" + units + "]";
  throw SceneError(msg);
}

std::string one_line(std::string s) {
  std::replace(s.begin(), s.end(), '\n', ' ');
  std::replace(s.begin(), s.end(), '\r', ' ');
  return s;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> d(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = d[0];
    d[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = d[j];
      d[j] = std::min({d[j] + 1, d[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return d[b.size()];
}

// "(known: a, b, c; did you mean 'b'?)" - typos are the usual cause of an unknown key.
std::string known_list(const std::vector<std::string>& known, const std::string& got) {
  std::string s = "(known: ";
  std::string best;
  std::size_t best_d = 3;  // suggest only near misses
  for (std::size_t k = 0; k < known.size(); ++k) {
    s += (k ? ", " : "") + known[k];
    const std::size_t dk = edit_distance(known[k], got);
    if (dk < best_d) best_d = dk, best = known[k];
  }
  if (!best.empty()) s += "; did you mean '" + best + "'?";
  return s + ")";
}

std::vector<std::string> sections() {
  std::vector<std::string> out;
  for (const auto& b : scene_bindings()) {
    std::string sec(b.key, std::strchr(b.key, '.'));
    if (std::find(out.begin(), out.end(), sec) == out.end()) out.push_back(sec);
  }
  out.push_back(wall_section);
  return out;
}

std::vector<std::string> keys_of(const std::string& section) {
  std::vector<std::string> out;
  if (section == wall_section) {
    for (const auto& b : wall_bindings()) out.push_back(b.key);
  } else {
    for (const auto& b : scene_bindings())
      if (std::string(b.key).rfind(section + ".", 0) == 0) out.push_back(b.key + section.size() + 1);
  }
  return out;
}

template <class Owner>
const Binding<Owner>* find(const std::vector<Binding<Owner>>& table, const std::string& key) {
  for (const auto& b : table)
    if (key == b.key) return &b;
  return nullptr;
}

// ---- a value from the file or the command line, before it is checked against its key ----

struct Input {
  std::variant<std::monostate, double, std::int64_t, bool, std::string> v;
  std::string shown;  // how the value is quoted in messages
};

Input from_toml(const toml::node& n) {
  if (auto f = n.as_floating_point()) return {f->get(), toml_double(f->get())};  // 50.0 stays 50.0
  if (auto i = n.as_integer()) return {i->get(), std::to_string(i->get())};
  if (auto b = n.as_boolean()) return {b->get(), b->get() ? "true" : "false"};
  if (auto s = n.as_string()) return {s->get(), toml_quote(s->get())};
  if (n.is_table()) return {std::monostate{}, "<table>"};
  if (n.is_array()) return {std::monostate{}, "<array>"};
  return {std::monostate{}, "<date/time>"};
}

Input from_field(const Ref& r) {
  return std::visit(
      [](auto* p) -> Input {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double>) return {*p, shortest(*p)};
        else if constexpr (std::is_same_v<T, bool>) return {*p, *p ? "true" : "false"};
        else if constexpr (std::is_same_v<T, std::string>) return {*p, toml_quote(*p)};
        else return {static_cast<std::int64_t>(*p), std::to_string(*p)};
      },
      r);
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(" \t");
  return std::string(s.substr(b, e - b + 1));
}

// Command-line text, read as the key's kind; what does not parse is left as a bare string so
// the kind check reports it like a wrong TOML type.
Input from_text(const Ref& r, const std::string& text) {
  const char* first = text.data();
  const char* last = first + text.size();
  if (first != last && *first == '+') ++first;  // from_chars has no leading '+'
  return std::visit(
      [&](auto* p) -> Input {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double>) {
          double d = 0;
          auto res = std::from_chars(first, last, d);
          if (res.ec == std::errc() && res.ptr == last && first != last) return {d, text};
        } else if constexpr (std::is_same_v<T, bool>) {
          if (text == "true") return {true, text};
          if (text == "false") return {false, text};
        } else if constexpr (std::is_same_v<T, std::string>) {
          const bool quoted = text.size() >= 2 && (text.front() == '"' || text.front() == '\'') &&
                              text.back() == text.front();
          const std::string s = quoted ? text.substr(1, text.size() - 2) : text;
          return {s, toml_quote(s)};
        } else {
          std::int64_t i = 0;
          auto res = std::from_chars(first, last, i);
          if (res.ec == std::errc() && res.ptr == last && first != last) return {i, text};
        }
        return {text, text};
      },
      r);
}

// Checks `in` against the key's kind and allowed values; stores it unless check_only.
void store(const Ref& r, const Input& in, const Allowed& a, const char* units, const std::string& source,
           const std::string& key, bool check_only = false) {
  const std::string allowed = allowed_text(a);
  // "must be a number >= 0", "must be an integer, one of 2, 3".
  const std::string suffix = allowed.empty() ? "" : " " + allowed;
  auto kind_req = [&](const char* kind) {
    return std::string("must be ") + kind + (a.choices.empty() ? suffix : ", " + allowed);
  };
  std::visit(
      [&](auto* p) {
        using T = std::remove_pointer_t<decltype(p)>;
        if constexpr (std::is_same_v<T, double>) {
          double d;
          if (auto f = std::get_if<double>(&in.v)) d = *f;
          else if (auto i = std::get_if<std::int64_t>(&in.v)) d = static_cast<double>(*i);
          else fail(source, key, in.shown, kind_req("a number"), units);
          if (!std::isfinite(d)) fail(source, key, in.shown, "must be a finite number" + suffix, units);
          if (!inside(a, d)) fail(source, key, in.shown, "must be " + allowed, units);
          if (!check_only) *p = d;
        } else if constexpr (std::is_same_v<T, bool>) {
          auto b = std::get_if<bool>(&in.v);
          if (!b) fail(source, key, in.shown, "must be true or false", units);
          if (!check_only) *p = *b;
        } else if constexpr (std::is_same_v<T, std::string>) {
          auto s = std::get_if<std::string>(&in.v);
          if (!s) fail(source, key, in.shown, kind_req("a string"), units);
          if (!a.choices.empty() && std::find(a.choices.begin(), a.choices.end(), *s) == a.choices.end())
            fail(source, key, in.shown, "must be " + allowed, units);
          if (!check_only) *p = *s;
        } else {
          auto i = std::get_if<std::int64_t>(&in.v);
          if (!i) fail(source, key, in.shown, kind_req("an integer"), units);
          if (!std::in_range<T>(*i)) {
            const std::string lim = allowed.empty()
                                        ? fmt::format("in [{}, {}]", std::numeric_limits<T>::min(),
                                                      std::numeric_limits<T>::max())
                                        : allowed;
            fail(source, key, in.shown, "must be " + lim, units);
          }
          const bool ok = a.choices.empty()
                              ? inside(a, static_cast<double>(*i))
                              : std::find(a.choices.begin(), a.choices.end(), std::to_string(*i)) !=
                                    a.choices.end();
          if (!ok) fail(source, key, in.shown, "must be " + allowed, units);
          if (!check_only) *p = static_cast<T>(*i);
        }
      },
      r);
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

void read_scene(const toml::table& root, Scene& s, const std::string& source) {
  const auto secs = sections();
  for (auto&& [k, node] : root) {
    const std::string sec(k.str());
    const std::string where = at_line(source, node);
    if (std::find(secs.begin(), secs.end(), sec) == secs.end())
      throw SceneError(fmt::format("{}: unknown {} '{}' {}", where, node.is_table() ? "section" : "top-level key",
                                   sec, known_list(secs, sec)));
    if (sec == wall_section) {
      if (!node.is_array_of_tables())
        fail(where, sec, from_toml(node).shown, "must be an array of tables [[wall]]", "");
      const auto& arr = *node.as_array();
      for (std::size_t idx = 0; idx < arr.size(); ++idx) {
        Scene::WallSpec w;
        read_wall(*arr[idx].as_table(), idx, w, source);
        s.walls.push_back(w);
      }
      continue;
    }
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
    const char* dot = std::strchr(b.key, '.');
    const std::string sec(b.key, dot);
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
         drop == o.drop && initial == o.initial && gravity == o.gravity && body == o.body && symmetry == o.symmetry && walls == o.walls && output == o.output;
}

void apply_override(Scene& s, const std::string& key_eq_value) {
  const std::string source = "--set";
  const auto eq = key_eq_value.find('=');
  if (eq == std::string::npos)
    throw SceneError(fmt::format("{}: '{}' is not key=value", source, key_eq_value));
  const std::string key = trim(std::string_view(key_eq_value).substr(0, eq));
  const std::string text = trim(std::string_view(key_eq_value).substr(eq + 1));

  const std::string prefix = std::string(wall_section) + ".";
  if (key.rfind(prefix, 0) == 0) {
    // wall.N.name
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
    return;
  }

  const auto* b = find(scene_bindings(), key);
  if (!b) {
    const auto secs = sections();
    const auto dot = key.find('.');
    const std::string sec = key.substr(0, dot);
    if (dot == std::string::npos || std::find(secs.begin(), secs.end(), sec) == secs.end())
      throw SceneError(fmt::format("{}: unknown section in key '{}' {}", source, key, known_list(secs, sec)));
    throw SceneError(fmt::format("{}: unknown key '{}' in [{}] {}", source, key, sec,
                                 known_list(keys_of(sec), key.substr(dot + 1))));
  }
  const Ref r = b->ref(s);
  store(r, from_text(r, text), b->allowed, b->units, source, key);
}

void validate_scene(const Scene& scene) {
  Scene s = scene;
  const std::string& source = s.source.empty() ? std::string("<scene>") : s.source;
  for (const auto& b : scene_bindings()) {
    const Ref r = b.ref(s);
    store(r, from_field(r), b.allowed, b.units, source, b.key, true);
  }
  for (std::size_t k = 0; k < s.walls.size(); ++k) {
    auto& w = s.walls[k];
    for (const auto& b : wall_bindings()) {
      const Ref r = b.ref(w);
      store(r, from_field(r), b.allowed, b.units, source, fmt::format("{}.{}.{}", wall_section, k, b.key), true);
    }
    // A zero normal has no direction: the wall would be undefined.
    if (w.normal_x == 0.0 && w.normal_y == 0.0)
      fail(source, fmt::format("{}.{}.normal", wall_section, k),
           fmt::format("({}, {})", shortest(w.normal_x), shortest(w.normal_y)), "must be non-zero", "");
  }
  // A body must lie wholly in the fluid side of every wall (the geometry cannot represent solids
  // that touch).
  if (s.body.radius > 0)
    for (std::size_t k = 0; k < s.walls.size(); ++k) {
      const auto& w = s.walls[k];
      const double nn = std::hypot(w.normal_x, w.normal_y);
      const double d = ((s.body.centre_x - w.point_x) * w.normal_x + (s.body.centre_y - w.point_y) * w.normal_y) / nn;
      if (!(d > s.body.radius))
        fail(source, "body.centre", fmt::format("({}, {})", shortest(s.body.centre_x), shortest(s.body.centre_y)),
             fmt::format("the body (radius {}) reaches {}.{} (centre {} m from it): solids must not touch",
                         shortest(s.body.radius), wall_section, k, shortest(d)),
             "");
    }
  // A symmetry line mirrors the whole scene: the body sits on it and moves along it, every wall
  // is its own mirror image near the line (horizontal) or stands on the modelled side (vertical).
  if (s.symmetry.enabled) {
    if (s.body.radius > 0 && s.body.centre_x != s.symmetry.x)
      fail(source, "body.centre_x", shortest(s.body.centre_x),
           fmt::format("must equal symmetry.x = {} (the body is centred on the mirror line)", shortest(s.symmetry.x)), "m");
    if (s.body.radius > 0 && (s.body.motion != "vertical" || s.body.velocity_x != 0.0))
      fail(source, "body.motion", "\"" + s.body.motion + "\"",
           "must be \"vertical\" with body.velocity_x = 0 on a symmetry line", "");
    if (s.gravity.g_x != 0.0)
      fail(source, "gravity.g_x", shortest(s.gravity.g_x), "must be 0 with a symmetry line (along it only)", "m/s^2");
    for (std::size_t k = 0; k < s.walls.size(); ++k) {
      const auto& w = s.walls[k];
      const bool horizontal = w.normal_x == 0.0;
      const bool vertical_on_side = w.normal_y == 0.0 && w.point_x > s.symmetry.x && w.normal_x < 0.0;
      if (!horizontal && !vertical_on_side)
        fail(source, fmt::format("{}.{}.normal_x", wall_section, k), shortest(w.normal_x),
             "with a symmetry line a wall must be horizontal (normal_x = 0) or vertical on the modelled side "
             "(point_x > symmetry.x, normal_x < 0, normal_y = 0)", "");
    }
  }
  // A drop on a wall needs that wall.
  if (s.drop.on_wall >= static_cast<int>(s.walls.size()))
    fail(source, "drop.on_wall", std::to_string(s.drop.on_wall),
         fmt::format("must name a [[wall]] (index 0..{}) or be -1", static_cast<int>(s.walls.size()) - 1), "");
  // Graded lattice: blocks laid in a wall's frame, graded away from a body.
  if (s.drop.coarsen_levels > 0) {
    const std::string levels = std::to_string(s.drop.coarsen_levels);
    if (s.drop.on_wall < 0)
      fail(source, "drop.coarsen_levels", levels, "needs a drop on a wall (drop.on_wall >= 0)", "");
    if (!(s.body.radius > 0))
      fail(source, "drop.coarsen_levels", levels, "needs a [body]: the lattice is graded away from its axis", "");
    if (s.drop.jitter > 0)
      fail(source, "drop.coarsen_levels", levels, "cannot be combined with drop.jitter > 0", "");
    if (s.drop.shape != "rectangle")
      fail(source, "drop.coarsen_levels", levels, "needs drop.shape = \"rectangle\" (a bath)", "");
    if (!(s.drop.coarsen_beyond > 0))
      fail(source, "drop.coarsen_beyond", shortest(s.drop.coarsen_beyond), "must be > 0 when drop.coarsen_levels > 0", "m");
  }
  // A bath lower than half a lattice spacing has no row of particles: the fluid would be empty.
  if (s.drop.shape == "rectangle" && s.drop.height > 0 &&
      std::lround(s.drop.height / (s.drop.L / s.drop.L_over_dx)) < 1)  // as lattice_rows()
    fail(source, "drop.height", shortest(s.drop.height),
         fmt::format("the bath has no lattice row (height < dx/2 = {} m): the fluid is empty",
                     shortest(0.5 * s.drop.L / s.drop.L_over_dx)),
         "");
  // Every point must lie inside some support circle, or the fluid has holes that the geometry
  // reports as free surface. A square lattice needs R > dx/sqrt2; displacing every particle by up
  // to jitter*dx per coordinate moves the worst point away by up to sqrt2*jitter*dx more.
  const double need = 1.0 / std::sqrt(2.0) + std::sqrt(2.0) * s.drop.jitter;
  if (s.kernel.R_over_dx < need)
    fail(source, "kernel.R_over_dx", shortest(s.kernel.R_over_dx),
         fmt::format("must be >= {} when drop.jitter = {} (lattice coverage needs R/dx >= 1/sqrt2 + sqrt2*jitter)",
                     shortest(need), shortest(s.drop.jitter)),
         "");
}

// Scene files are ASCII. toml++ 3.3 (Debian 12) reaches undefined behaviour on some non-ASCII
// input instead of reporting an error (marzer/tomlplusplus issues 190 and 295, found here by
// `make fuzz`), so such bytes are refused before the parser sees them.
static void require_ascii(const std::string& text, const std::string& source_name) {
  int line = 1, col = 1;
  for (unsigned char c : text) {
    if (c >= 0x80 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t'))
      throw SceneError(fmt::format("{}:{}:{}: byte 0x{:02x}: scene files must be plain ASCII text", source_name, line,
                                   col, static_cast<unsigned>(c)));
    if (c == '\n') { ++line; col = 1; } else { ++col; }
  }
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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw SceneError(fmt::format("{}: cannot read scene file: {}", path, std::strerror(errno)));
  std::ostringstream ss;
  ss << in.rdbuf();
  if (in.bad()) throw SceneError(fmt::format("{}: cannot read scene file: {}", path, std::strerror(errno)));
  return parse_scene(ss.str(), path, overrides);
}

std::vector<SceneKeyInfo> scene_keys() {
  std::vector<SceneKeyInfo> out;
  Scene s;
  for (const auto& b : scene_bindings()) {
    const Ref r = b.ref(s);
    out.push_back({b.key, kind_name(r), allowed_text(b.allowed), b.units, b.help, field_text(r)});
  }
  Scene::WallSpec w;
  for (const auto& b : wall_bindings()) {
    const Ref r = b.ref(w);
    out.push_back({fmt::format("{}.N.{}", wall_section, b.key), kind_name(r), allowed_text(b.allowed), b.units,
                   b.help, field_text(r)});
  }
  return out;
}

std::string scene_reference() {
  const auto keys = scene_keys();
  std::size_t wk = 3, wd = 7, wa = 7, wu = 5;
  for (const auto& k : keys) {
    wk = std::max(wk, k.key.size());
    wd = std::max(wd, k.default_value.size());
    wa = std::max(wa, k.allowed.size());
    wu = std::max(wu, k.units.size());
  }
  std::string out = fmt::format("{:<{}}  {:<7}  {:<{}}  {:<{}}  {:<{}}  {}\n", "key", wk, "kind", "default", wd,
                                "allowed", wa, "units", wu, "meaning");
  for (const auto& k : keys)
    out += fmt::format("{:<{}}  {:<7}  {:<{}}  {:<{}}  {:<{}}  {}\n", k.key, wk, k.kind, k.default_value, wd,
                       k.allowed.empty() ? "any" : k.allowed, wa, k.units.empty() ? "-" : k.units, wu, k.help);
  out += "[[wall]] is an array of tables: repeat it once per wall; override as wall.0.theta_e=110.\n";
  return out;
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
