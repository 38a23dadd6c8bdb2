// The scene's key table: one line per key. Order here is the order in to_toml(); scene_keys.hpp
// says what a binding holds.
#include "scene_keys.hpp"

#include <algorithm>
#include <cstring>
#include <utility>

#include <fmt/format.h>

namespace fvpm::scene_detail {

namespace {
Allowed any() { return {}; }
Allowed ge(double lo) { return {lo, inf, false, false, {}}; }
Allowed gt(double lo) { return {lo, inf, true, false, {}}; }
Allowed closed(double lo, double hi) { return {lo, hi, false, false, {}}; }
Allowed open_closed(double lo, double hi) { return {lo, hi, true, false, {}}; }
Allowed open(double lo, double hi) { return {lo, hi, true, true, {}}; }
Allowed one_of(std::vector<std::string> c) { return {-inf, inf, false, false, std::move(c)}; }
}  // namespace

// A capture-less lambda returning the address of a member: the table's only boilerplate.
#define FVPM_FIELD(Owner, member) [](Owner& o) -> Ref { return &o.member; }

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
      {"symmetry.enabled", FVPM_FIELD(Scene, symmetry.enabled), any(), "", "model only the side x > symmetry.x of a mirror-symmetric scene (ghost particles mirror it)"},
      {"symmetry.x", FVPM_FIELD(Scene, symmetry.x), any(), "m", "the mirror line x = symmetry.x"},
      {"symmetry.horizontal", FVPM_FIELD(Scene, symmetry.horizontal), any(), "", "also mirror about the horizontal line y = symmetry.y: model only the quarter x > symmetry.x, y > symmetry.y of a doubly symmetric free drop (needs symmetry.enabled; no body, walls or gravity); diagnostics and probes report the whole drop"},
      {"symmetry.y", FVPM_FIELD(Scene, symmetry.y), any(), "m", "the horizontal mirror line y = symmetry.y"},
      {"gravity.g_x", FVPM_FIELD(Scene, gravity.g_x), any(), "m/s^2", "gravity, x"},
      {"gravity.g_y", FVPM_FIELD(Scene, gravity.g_y), any(), "m/s^2", "gravity, y"},
      {"output.history_every", FVPM_FIELD(Scene, output.history_every), ge(1), "steps", "history.csv row every N steps"},
      {"output.snapshots", FVPM_FIELD(Scene, output.snapshots), closed(0, 1000000), "", "number of snapshots, evenly spaced in time"},
      {"output.snapshot_format", FVPM_FIELD(Scene, output.snapshot_format), one_of({"vtp", "csv"}), "", "snapshot files: vtp (ParaView, listed in run.pvd) | csv (x, y, u, v, p, free_surface; body in a # line)"},
      {"output.progress", FVPM_FIELD(Scene, output.progress), any(), "", "print progress to stderr"},
      {"probe.rayleigh.enabled", FVPM_FIELD(Scene, probe.rayleigh.enabled), any(), "", "history column t_star = t / tau, tau = 2 pi sqrt(rho0 R^3 / (6 sigma)) the Rayleigh period of the drop's n = 2 mode, R at step 0; a [probe.rayleigh] section sets it"},
      {"probe.capillary_scale.enabled", FVPM_FIELD(Scene, probe.capillary_scale.enabled), any(), "", "history columns KE_star = KE / (sigma P), P the initial free perimeter (of the modelled half with a vertical mirror line alone, whose KE is the half's), and u_star = max speed / (sigma / mu); a [probe.capillary_scale] section sets it"},
      {"probe.at_rest.enabled", FVPM_FIELD(Scene, probe.at_rest.enabled), any(), "", "ends the run once KE / (sigma P) (capillary_scale's KE_star) has stayed <= KE_star for hold seconds (summary.json at_rest, stop_reason 'at rest'); a [probe.at_rest] section sets it"},
      {"probe.at_rest.KE_star", FVPM_FIELD(Scene, probe.at_rest.KE_star), gt(0), "", "the threshold on KE / (sigma P)"},
      {"probe.at_rest.hold", FVPM_FIELD(Scene, probe.at_rest.hold), ge(0), "s", "how long KE_star must stay below the threshold without a break; longer than the slowest period the scene rings at"},
      {"probe.laplace_pressure.enabled", FVPM_FIELD(Scene, probe.laplace_pressure.enabled), any(), "", "history columns eps_p = (p_mean - p_AN) / p_AN and p_spread = max |p_i - p_mean| / p_AN, p_AN = sigma / R; a [probe.laplace_pressure] section sets it"},
      {"probe.contact_angle.enabled", FVPM_FIELD(Scene, probe.contact_angle.enabled), any(), "", "history columns theta ... fit_rms: contact angle of the drop on wall drop.on_wall by circle fit, with cross-checks; a [probe.contact_angle] section sets it"},
      {"probe.contact_angle.exclusion", FVPM_FIELD(Scene, probe.contact_angle.exclusion), ge(0), "dx", "free-surface points nearer the wall than this many lattice spacings are left out of the circle fit"},
      {"probe.body_watch.enabled", FVPM_FIELD(Scene, probe.body_watch.enabled), any(), "", "float/sink classifier of a dynamic [body] under gravity: stops the run once the outcome is decided (summary.json impact); a [probe.body_watch] section sets it"},
      {"probe.body_watch.sink_depth", FVPM_FIELD(Scene, probe.body_watch.sink_depth), ge(0), "m", "the body sinks when its top passes this depth below the undisturbed surface; > 0 with the probe on"},
  };
  return table;
}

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

std::string section_of(const char* key) { return std::string(key, std::strrchr(key, '.')); }

std::vector<std::string> sections() {
  std::vector<std::string> out;
  for (const auto& b : scene_bindings()) {
    const std::string sec = section_of(b.key);
    if (std::find(out.begin(), out.end(), sec) == out.end()) out.push_back(sec);
  }
  out.push_back(wall_section);
  return out;
}

std::vector<std::string> top_level_sections() {
  std::vector<std::string> out;
  for (const std::string& sec : sections()) {
    const std::string top = sec.substr(0, sec.find('.'));
    if (std::find(out.begin(), out.end(), top) == out.end()) out.push_back(top);
  }
  return out;
}

std::vector<std::string> probe_names() {
  std::vector<std::string> out;
  const std::string prefix = std::string(probe_section) + ".";
  for (const std::string& sec : sections())
    if (sec.rfind(prefix, 0) == 0) out.push_back(sec.substr(prefix.size()));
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

}  // namespace fvpm::scene_detail

namespace fvpm {

using namespace scene_detail;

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

}  // namespace fvpm
