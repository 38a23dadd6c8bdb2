// validate_scene: every key against its table entry (scene_keys.cpp), then the checks that span
// several keys. A scene that passes can be set up: no later stage meets an impossible input.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <string>

#include <fmt/format.h>

#include "scene_keys.hpp"

namespace fvpm {

using namespace scene_detail;

namespace {

constexpr double max_lattice_cells = 1e9;

// Every key's value against its kind and allowed values, as if it had been read from a file.
void check_fields(Scene& s, const std::string& source) {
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
}

// A body must lie wholly in the fluid side of every wall (the geometry cannot represent solids
// that touch).
void check_body_clear_of_walls(const Scene& s, const std::string& source) {
  if (!(s.body.radius > 0)) return;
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
}

// The horizontal line makes a quarter scene of a free drop: the second line of the vertical one,
// with nothing that is not its own mirror image about both. Gravity along the vertical line points
// across the horizontal one; a body could not be centred on both lines and move; a wall would have
// to be its own image about both lines or stand clear of both, which a free drop does not need.
void check_horizontal_symmetry(const Scene& s, const std::string& source) {
  if (!s.symmetry.horizontal) return;
  if (!s.symmetry.enabled)
    fail(source, "symmetry.horizontal", "true",
         "needs symmetry.enabled = true (the vertical line x = symmetry.x): the two lines model a quarter", "");
  if (s.gravity.g_y != 0.0)
    fail(source, "gravity.g_y", shortest(s.gravity.g_y), "must be 0 with the horizontal symmetry line (symmetry.horizontal)",
         "m/s^2");
  if (s.body.radius > 0)
    fail(source, "body.radius", shortest(s.body.radius),
         "must be 0 with the horizontal symmetry line (symmetry.horizontal): a quarter scene has no body", "m");
  if (!s.walls.empty())
    fail(source, "symmetry.horizontal", "true",
         fmt::format("cannot be combined with walls (the scene has {} [[{}]]): a quarter scene is a free drop",
                     s.walls.size(), wall_section), "");
}

// A symmetry line mirrors the whole scene: the body sits on it and moves along it, every wall
// is its own mirror image near the line (horizontal) or stands on the modelled side (vertical).
void check_symmetry(const Scene& s, const std::string& source) {
  check_horizontal_symmetry(s, source);
  if (!s.symmetry.enabled) return;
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

// Graded lattice: blocks laid in a wall's frame, graded away from a body.
void check_graded_lattice(const Scene& s, const std::string& source) {
  if (s.drop.coarsen_levels <= 0) return;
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

// The fluid the drop keys lay out: on an existing wall, with at least one row, and covered by the
// support circles.
void check_drop(const Scene& s, const std::string& source) {
  // A drop on a wall needs that wall.
  if (s.drop.on_wall >= static_cast<int>(s.walls.size()))
    fail(source, "drop.on_wall", std::to_string(s.drop.on_wall),
         fmt::format("must name a [[wall]] (index 0..{}) or be -1", static_cast<int>(s.walls.size()) - 1), "");
  check_graded_lattice(s, source);
  // A bath lower than half a lattice spacing has no row of particles: the fluid would be empty.
  if (s.drop.shape == "rectangle" && s.drop.height > 0 &&
      std::lround(s.drop.height / (s.drop.L / s.drop.L_over_dx)) < 1)  // as lattice_rows()
    fail(source, "drop.height", shortest(s.drop.height),
         fmt::format("the bath has no lattice row (height < dx/2 = {} m): the fluid is empty",
                     shortest(0.5 * s.drop.L / s.drop.L_over_dx)),
         "");
  // The lattice is laid cell by cell: bound the cells before any is visited (lattice_rows is an int).
  const double rows = s.drop.shape == "rectangle" && s.drop.height > 0 ? s.drop.height / (s.drop.L / s.drop.L_over_dx)
                                                                       : s.drop.L_over_dx;
  if (!(s.drop.L_over_dx * rows <= max_lattice_cells)) {
    const bool tall = s.drop.shape == "rectangle" && rows > s.drop.L_over_dx;
    fail(source, tall ? "drop.height" : "drop.L_over_dx", tall ? shortest(s.drop.height) : std::to_string(s.drop.L_over_dx),
         fmt::format("the lattice has {} x {:.4g} cells, more than {:.0e}", s.drop.L_over_dx, rows, max_lattice_cells),
         tall ? "m" : "");
  }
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

// A probe measures what the scene has: the contact angle a drop on a wall; the rest criterion
// surface tension (its energy scale); the float/sink watch a dynamic body, gravity (the
// undisturbed surface is its datum) and a sink depth.
void check_probes(const Scene& s, const std::string& source) {
  const auto& p = s.probe;
  if (p.contact_angle.enabled && s.drop.on_wall < 0)
    fail(source, "probe.contact_angle.enabled", "true", "needs a drop on a wall (drop.on_wall >= 0)", "");
  // With a mirror line the probe measures the drop and its image as one: the drop is centred on it.
  if (p.contact_angle.enabled && s.symmetry.enabled && s.drop.centre_x != s.symmetry.x)
    fail(source, "drop.centre_x", shortest(s.drop.centre_x),
         fmt::format("must equal symmetry.x = {} with [probe.contact_angle] (the drop is measured with its mirror "
                     "image, centred on the line)", shortest(s.symmetry.x)), "m");
  if (p.contact_angle.enabled && s.symmetry.enabled && s.drop.on_wall >= 0 &&
      s.drop.on_wall < static_cast<int>(s.walls.size()) && s.walls[s.drop.on_wall].normal_x != 0.0)
    fail(source, fmt::format("{}.{}.normal_x", wall_section, s.drop.on_wall), shortest(s.walls[s.drop.on_wall].normal_x),
         "must be 0 with [probe.contact_angle] and a symmetry line: the drop sits on the floor across the line", "");
  if (p.at_rest.enabled && !(s.fluid.sigma > 0))
    fail(source, "probe.at_rest.enabled", "true", "needs surface tension (fluid.sigma > 0): KE_star is KE / (sigma P)", "");
  if (!p.body_watch.enabled) return;
  if (!(s.body.radius > 0 && s.body.density > 0))
    fail(source, "probe.body_watch.enabled", "true", "needs a dynamic [body] (body.radius > 0, body.density > 0)", "");
  if (s.gravity.g_x == 0.0 && s.gravity.g_y == 0.0)
    fail(source, "probe.body_watch.enabled", "true", "needs gravity: the undisturbed surface is its datum", "");
  if (!(p.body_watch.sink_depth > 0))
    fail(source, "probe.body_watch.sink_depth", shortest(p.body_watch.sink_depth), "must be > 0 with [probe.body_watch]",
         "m");
}

// run.name goes into CSV comment lines, JSON and the progress line: no line break, quote, comma
// or control character can reach them.
void check_name(const Scene& s, const std::string& source) {
  const std::string& name = s.run.name;
  const bool safe = !name.empty() && name.size() <= 100 && name.front() != ' ' && name.back() != ' ' &&
                    std::all_of(name.begin(), name.end(), [](char c) {
                      return std::isalnum(static_cast<unsigned char>(c)) || (c != 0 && std::strchr(" ._+-=", c) != nullptr);
                    });
  if (!safe)
    fail(source, "run.name", toml_quote(name),
         "must be 1 to 100 letters, digits, spaces (not at the ends) or . _ + - =", "");
}

}  // namespace

void validate_scene(const Scene& scene) {
  Scene s = scene;  // the bindings hand out mutable references; read them from a copy
  const std::string& source = s.source.empty() ? std::string("<scene>") : s.source;
  check_fields(s, source);
  check_name(s, source);
  check_body_clear_of_walls(s, source);
  check_symmetry(s, source);
  check_drop(s, source);
  check_probes(s, source);
}

}  // namespace fvpm
