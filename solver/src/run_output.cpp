// The files and console lines of a run (run_output.hpp): their formats, apart from simulation.cpp,
// which only decides when each is written.
#include "run_output.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <limits>

#include <fmt/format.h>

#include "fvpm/vtk.hpp"

namespace fvpm::detail {

std::string snapshot_vtp(const ParticleState& s, const StageWork& w) {
  // The real particles only (with a symmetry line the stage arrays also hold the ghosts).
  const auto n = static_cast<std::ptrdiff_t>(s.size());
  auto real = [n](const auto& v) { return std::vector<double>(v.begin(), v.begin() + n); };
  const std::vector<double> fs = real(w.geo.free_surface), p = real(w.prim.p), rho = real(w.prim.rho),
                            V = real(w.geo.V), u = real(w.prim.u), v = real(w.prim.v);
  return vtp_points(s.x, s.y, {{"pressure", &p}, {"density", &rho}, {"volume", &V}, {"free_surface", &fs}},
                    {{"velocity", {&u, &v}}}, VtkEncoding::base64);
}

namespace {

// Contact-angle columns, written when the drop rests on a wall (drop.on_wall >= 0).
constexpr const char* contact_columns[] = {"theta", "theta_hb", "theta_area", "theta_d", "base_width",
                                           "base_mid", "cap_height", "R_c", "fit_rms", "min_wall_distance"};

// Body columns, written when the scene has a [body].
constexpr const char* body_columns[] = {"body_x", "body_y", "body_u", "body_v", "body_Fx", "body_Fy", "body_contacts"};

// The history table's columns and '#' lines, without rows.
CsvTable history_head(const std::vector<std::string>& provenance, bool contact, bool body) {
  CsvTable t({"t", "t_star", "dt"});
  t.column("dt_limiter", CsvTable::Kind::integer);
  for (const char* c : {"KE", "KE_star", "max_speed", "Mach_max", "u_star", "R", "eps_p", "p_spread"}) t.column(c);
  t.column("n_free_surface", CsvTable::Kind::integer);
  for (const char* c : {"centroid_x", "centroid_y", "momentum_x", "momentum_y", "angular_momentum", "mass",
                        "K_star", "D_moment", "V_drift", "wall_time"})
    t.column(c);
  if (contact)
    for (const char* c : contact_columns) t.column(c);
  if (body)
    for (const char* c : body_columns) t.column(c);
  for (const auto& p : provenance) t.comment(p);
  if (body)
    t.comment("body_x, body_y [m], body_u, body_v [m/s]: centre and velocity of the disc; body_Fx, body_Fy: fluid "
              "force on it [N/m] (pressure incl. hydrostatic, shear, capillary); body_contacts: contact points");
  t.comment("dt_limiter: 0 acoustic, 1 viscous, 2 capillary, 3 gravity, 4 end_time");
  if (contact)
    t.comment("contact angle through the liquid [deg] (docs/method.md 9.3): theta circle fit, theta_hb = 2 atan(2h/b), "
              "theta_area from sum V_i = R_c^2 (theta - sin theta cos theta), theta_d paper Fig. 3 at the contact "
              "points; base_width, base_mid (along the wall tangent), cap_height, R_c, fit_rms, min_wall_distance [m]");
  return t;
}

// One history row's values, in the column order of history_head.
std::vector<double> history_values(const HistoryRow& h, bool contact, bool body) {
  const Diagnostics& d = h.d;
  std::vector<double> v{h.t, h.t_star, h.dt, double(static_cast<int>(h.limiter)), d.KE, h.KE_star, d.max_speed,
                        d.Mach_max, h.u_star, d.R_drop, d.eps_p, d.p_spread, double(d.n_free_surface),
                        d.centroid.x(), d.centroid.y(), d.momentum.x(), d.momentum.y(), d.angular_momentum, d.mass,
                        d.K_star, d.D_moment, d.V_drift, h.wall};
  if (contact) {
    const ContactAngle& c = d.contact;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    for (double x : {c.ok ? c.theta : nan, c.ok ? c.theta_hb : nan, c.ok ? c.theta_area : nan,
                     c.ok ? c.theta_d : nan, c.ok ? c.base : nan, c.ok ? c.base_mid : nan, c.ok ? c.height : nan,
                     c.ok ? c.R_c : nan, c.ok ? c.fit_rms : nan, d.min_wall_distance})
      v.push_back(x);
  }
  if (body)
    for (double x : {h.body_centre.x(), h.body_centre.y(), h.body_velocity.x(), h.body_velocity.y(),
                     h.body_force.x(), h.body_force.y(), double(h.body_contacts)})
      v.push_back(x);
  return v;
}

}  // namespace

CsvTable history_table(const std::vector<HistoryRow>& rows, const std::vector<std::string>& provenance,
                       bool contact, bool body) {
  CsvTable t = history_head(provenance, contact, body);
  for (const HistoryRow& h : rows) t.row(history_values(h, contact, body));
  return t;
}

CsvTable final_table(const ParticleState& s, const StageWork& w, const std::vector<std::string>& provenance) {
  CsvTable t({"x", "y", "u", "v", "rho", "p", "V", "m", "R"});
  t.column("free_surface", CsvTable::Kind::integer);
  for (const auto& p : provenance) t.comment(p);
  for (int i = 0; i < s.size(); ++i)
    t.row({s.x[i], s.y[i], w.prim.u[i], w.prim.v[i], w.prim.rho[i], w.prim.p[i], w.geo.V[i], s.m[i], s.R[i],
           double(w.geo.free_surface[i])});
  return t;
}

CsvTable csv_snapshot(const ParticleState& s, const StageWork& w, const Solids& solids,
                      const std::vector<std::string>& provenance, double time) {
  std::vector<std::string> notes = provenance;
  notes.push_back(fmt::format("t = {:.17g} s", time));
  for (std::size_t k = 0; k < solids.discs.size(); ++k)
    notes.push_back(fmt::format("body {} centre {:.17g} {:.17g} radius {:.17g}", k, s.body[4 * k], s.body[4 * k + 1],
                                solids.discs[k].radius));
  return final_table(s, w, notes);
}

namespace {

// summary.json's "final": the last diagnostics, with the contact angle and the wall distance
// when the scene has them.
nlohmann::json final_json(const Scene& scene, const RunResult& res, bool solids) {
  const Diagnostics& d = res.final;
  const double t = res.t_final;
  nlohmann::json f = {{"t", t}, {"t_star", t / res.tau}, {"KE_star", res.KE_star}, {"u_star", res.u_star},
                      {"eps_p", d.eps_p}, {"p_spread", d.p_spread}, {"R_drop", d.R_drop}, {"p_AN", d.p_AN},
                      {"Mach_max", d.Mach_max}, {"mass", d.mass}, {"momentum", {d.momentum.x(), d.momentum.y()}},
                      {"angular_momentum", d.angular_momentum}, {"n_free_surface", d.n_free_surface},
                      {"V_drift", d.V_drift}};
  if (scene.drop.on_wall >= 0 && d.contact.ok) {
    const ContactAngle& c = d.contact;
    f["contact_angle"] = {{"wall", scene.drop.on_wall}, {"theta_e", scene.walls[scene.drop.on_wall].theta_e},
                          {"theta", c.theta}, {"theta_hb", c.theta_hb}, {"theta_area", c.theta_area},
                          {"theta_d", c.theta_d}, {"R_c", c.R_c}, {"y_c", c.y_c}, {"fit_rms", c.fit_rms},
                          {"fit_points", c.fit_points}, {"base_width", c.base}, {"base_mid", c.base_mid},
                          {"cap_height", c.height}, {"contact_points", c.contact_points}};
  }
  if (solids) f["min_wall_distance"] = d.min_wall_distance;
  return f;
}

// The body, gravity and float/sink entries, for the scenes that have them.
void add_body_entries(const SummarySource& src, const RunResult& res, nlohmann::json& j) {
  if (src.body) {
    const HistoryRow& hb = *src.body;
    j["body"] = {{"centre", {hb.body_centre.x(), hb.body_centre.y()}},
                 {"velocity", {hb.body_velocity.x(), hb.body_velocity.y()}},
                 {"force", {hb.body_force.x(), hb.body_force.y()}}, {"contacts", hb.body_contacts}};
  }
  if (src.cfg.gravity()) j["hydrostatic_datum"] = src.cfg.hydro.datum();
  if (res.impact.watched)
    j["impact"] = {{"outcome", res.impact.outcome}, {"t_decided", res.impact.t_decided},
                   {"max_depth", res.impact.max_depth}, {"evidence", res.impact.evidence}};
}

}  // namespace

nlohmann::json summary_json(const SummarySource& src, const RunResult& res) {
  nlohmann::json j;
  j["run_info"] = to_json(src.info);
  j["scene"] = {{"name", src.scene.run.name}, {"hash", fmt::format("{:016x}", src.scene.scene_hash())}};
  j["particles"] = src.particles;
  j["steps"] = res.steps;
  j["stop_reason"] = res.stop_reason;
  if (!src.restart.empty())
    j["restart"] = {{"from", src.restart.string()}, {"step", res.first_step}, {"wall_seconds_before", res.wall_seconds_before}};
  if (!res.checkpoint.empty()) j["checkpoint"] = res.checkpoint.filename().string();
  j["wall_seconds"] = res.wall_seconds;  // this process, like the timers and the rate
  j["wall_seconds_total"] = res.wall_seconds_before + res.wall_seconds;  // the whole run, restarts included
  j["particle_steps_per_second"] = res.particle_steps_per_second;
  j["final"] = final_json(src.scene, res, src.solids);
  const PhaseTimers& tm = res.timers;
  j["timers"] = {{"neighbours", tm.neighbours}, {"geometry", tm.geometry}, {"fluxes", tm.fluxes},
                 {"surface_tension", tm.surface_tension}, {"integration", tm.integration}, {"output", tm.output}};
  add_body_entries(src, res, j);
  return j;
}

Progress::Progress(bool quiet, double t_end) : quiet_(quiet), tty_(isatty(fileno(stderr))), t_end_(t_end) {}

void Progress::update(long step, double t, double dt, DtLimiter lim, double KE_star, double umax, double wall,
                      long psteps) {
  if (quiet_) return;
  const double frac = t / t_end_;
  if (!tty_ && frac < next_) return;
  next_ = std::floor(frac * 10.0 + 1.0) / 10.0;
  const double eta = frac > 0 ? wall * (1.0 - frac) / frac : 0.0;
  std::fprintf(stderr, "%sstep %ld  t/t_end %.3f  dt %.3g (%s)  KE* %.3e  |u|max %.3e  ETA %.0fs  %.3g p-steps/s%s",
               tty_ ? "\r" : "", step, frac, dt, to_string(lim), KE_star, umax, eta, wall > 0 ? psteps / wall : 0.0,
               tty_ ? "   " : "\n");
}

void Progress::done() {
  if (!quiet_ && tty_) std::fprintf(stderr, "\n");
}

void print_timers(const PhaseTimers& t, double wall) {
  const std::pair<const char*, double> rows[] = {{"neighbours", t.neighbours}, {"geometry", t.geometry},
                                                 {"fluxes", t.fluxes}, {"surface tension", t.surface_tension},
                                                 {"integration", t.integration}, {"output", t.output}};
  std::fprintf(stderr, "phase             seconds   share\n");
  for (const auto& [name, s] : rows) std::fprintf(stderr, "%-16s %8.3f  %5.1f%%\n", name, s, 100.0 * s / wall);
  std::fprintf(stderr, "%-16s %8.3f\n", "total (wall)", wall);
}

}  // namespace fvpm::detail
