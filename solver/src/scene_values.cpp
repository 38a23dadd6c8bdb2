// A key's value: its text in files and messages, and reading and checking it against the key's
// kind and allowed values (scene_keys.hpp).
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <utility>

#include <fmt/format.h>

#include "scene_keys.hpp"

namespace fvpm::scene_detail {

namespace {
bool inside(const Allowed& a, double v) {
  if (a.lo_open ? !(v > a.lo) : !(v >= a.lo)) return false;
  if (a.hi_open ? !(v < a.hi) : !(v <= a.hi)) return false;
  return true;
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

}  // namespace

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

// ---- errors ----

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& shown,
                       const std::string& requirement, const std::string& units) {
  std::string msg = fmt::format("{}: key '{}' = {}: {}", source, key, shown, requirement);
  if (!units.empty()) msg += " [" + units + "]";
  throw SceneError(msg);
}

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

// ---- reading and checking ----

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

namespace {

// One value against one key: what the messages of a failed check need.
struct Check {
  const Input& in;
  const Allowed& a;
  const char* units;
  const std::string& source;
  const std::string& key;
  std::string allowed = allowed_text(a);
  // "must be a number >= 0", "must be an integer, one of 2, 3".
  std::string suffix = allowed.empty() ? "" : " " + allowed;

  [[noreturn]] void reject(const std::string& requirement) const { fail(source, key, in.shown, requirement, units); }
  std::string kind_req(const char* kind) const {
    return std::string("must be ") + kind + (a.choices.empty() ? suffix : ", " + allowed);
  }
};

void store_value(double* p, const Check& c, bool check_only) {
  double d;
  if (auto f = std::get_if<double>(&c.in.v)) d = *f;
  else if (auto i = std::get_if<std::int64_t>(&c.in.v)) d = static_cast<double>(*i);
  else c.reject(c.kind_req("a number"));
  if (!std::isfinite(d)) c.reject("must be a finite number" + c.suffix);
  if (!inside(c.a, d)) c.reject("must be " + c.allowed);
  if (!check_only) *p = d;
}

void store_value(bool* p, const Check& c, bool check_only) {
  auto b = std::get_if<bool>(&c.in.v);
  if (!b) c.reject("must be true or false");
  if (!check_only) *p = *b;
}

void store_value(std::string* p, const Check& c, bool check_only) {
  auto s = std::get_if<std::string>(&c.in.v);
  if (!s) c.reject(c.kind_req("a string"));
  if (!c.a.choices.empty() && std::find(c.a.choices.begin(), c.a.choices.end(), *s) == c.a.choices.end())
    c.reject("must be " + c.allowed);
  if (!check_only) *p = *s;
}

// The integer kinds (int, long, unsigned): the value must also fit the field's type.
template <class T>
void store_value(T* p, const Check& c, bool check_only) {
  auto i = std::get_if<std::int64_t>(&c.in.v);
  if (!i) c.reject(c.kind_req("an integer"));
  if (!std::in_range<T>(*i)) {
    const std::string lim = c.allowed.empty() ? fmt::format("in [{}, {}]", std::numeric_limits<T>::min(),
                                                            std::numeric_limits<T>::max())
                                              : c.allowed;
    c.reject("must be " + lim);
  }
  const auto& choices = c.a.choices;
  const bool ok = choices.empty() ? inside(c.a, static_cast<double>(*i))
                                  : std::find(choices.begin(), choices.end(), std::to_string(*i)) != choices.end();
  if (!ok) c.reject("must be " + c.allowed);
  if (!check_only) *p = static_cast<T>(*i);
}

}  // namespace

void store(const Ref& r, const Input& in, const Allowed& a, const char* units, const std::string& source,
           const std::string& key, bool check_only) {
  const Check c{in, a, units, source, key};
  std::visit([&](auto* p) { store_value(p, c, check_only); }, r);
}

}  // namespace fvpm::scene_detail
