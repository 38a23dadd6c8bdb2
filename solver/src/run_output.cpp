// The files and console lines of a run (run_output.hpp): their formats, apart from simulation.cpp,
// which only decides when each is written.
#include "run_output.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <numbers>
#include <numeric>
#include <optional>

#include <fmt/format.h>

namespace fvpm::detail {

namespace {

// Every snapshot file's field data: the time [s] as TIME (and as TimeValue, the array VTK's XML
// readers take a file's time from, so a snap_*.vtp series opened without run.pvd has its times
// too) and the step as CYCLE.
std::vector<VtkArray> time_fields(long step, double time) {
  return {{"TIME", 1, std::vector<double>{time}},
          {"CYCLE", 1, std::vector<std::int64_t>{step}},
          {"TimeValue", 1, std::vector<double>{time}}};
}

// Segments per disc outline: at radius r the chord's gap to the circle is r (1 - cos(pi/128)) ~
// 3e-4 r, far below a pixel at any zoom that shows the particles.
constexpr int circle_segments = 128;

// An axis-aligned box, grown by the points it is given.
struct Box {
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  void add(double x, double y, double r = 0) {
    x0 = std::min(x0, x - r), x1 = std::max(x1, x + r);
    y0 = std::min(y0, y - r), y1 = std::max(y1, y + r);
  }
  Vec2 centre() const { return Vec2(0.5 * (x0 + x1), 0.5 * (y0 + y1)); }
};

// The part of a wall's line to draw: inside `box` and on the fluid side of every other wall (so
// walls meeting at a corner stop there). None when empty.
std::optional<std::pair<Vec2, Vec2>> wall_segment(const Solids& solids, std::size_t b, const Box& box, Vec2 c) {
  const Wall& wall = solids.walls[b];
  const Vec2 n = wall.normal, t(-n.y(), n.x());
  const Vec2 p0 = c - (c - wall.point).dot(n) * n;  // the line's point nearest the fluid's centre
  const double scale = std::max(box.x1 - box.x0, box.y1 - box.y0);
  double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
  // The points p0 + s t with a . x >= beta.
  auto keep = [&](Vec2 a, double beta) {
    const double at = a.dot(t), r = beta - a.dot(p0);
    if (std::abs(at) < 1e-12) {
      if (r > 1e-12 * scale) hi = lo;  // parallel to the bound and beyond it
      return;
    }
    if (at > 0) lo = std::max(lo, r / at);
    else hi = std::min(hi, r / at);
  };
  keep(Vec2(1, 0), box.x0);
  keep(Vec2(-1, 0), -box.x1);
  keep(Vec2(0, 1), box.y0);
  keep(Vec2(0, -1), -box.y1);
  for (std::size_t j = 0; j < solids.walls.size(); ++j)
    if (j != b) keep(solids.walls[j].normal, solids.walls[j].normal.dot(solids.walls[j].point));
  if (!(hi > lo)) return std::nullopt;
  return std::make_pair(Vec2(p0 + lo * t), Vec2(p0 + hi * t));
}

}  // namespace

std::string snapshot_vtp(const ParticleState& s, const StageWork& w, long step, double time) {
  // The real particles only (with a symmetry line the stage arrays also hold the ghosts).
  const auto n = static_cast<std::ptrdiff_t>(s.size());
  auto real = [n](const auto& v) { return std::vector<double>(v.begin(), v.begin() + n); };
  std::vector<std::int64_t> id(static_cast<std::size_t>(n));
  std::iota(id.begin(), id.end(), std::int64_t{0});
  const std::vector<std::int32_t> fs(w.geo.free_surface.begin(), w.geo.free_surface.begin() + n);
  VtkPolyData pd;
  pd.points = vtk_xy0(s.x, s.y);
  // One vertex cell per point, so ParaView shows the points without a Glyph filter.
  for (std::ptrdiff_t i = 0; i < n; ++i) pd.add_vertex(i);
  pd.point_data = {{"id", 1, id},
                   {"support_radius", 1, s.R},
                   {"mass", 1, s.m},
                   {"volume", 1, real(w.geo.V)},
                   {"density", 1, real(w.prim.rho)},
                   {"pressure", 1, real(w.prim.p)},
                   {"velocity", 3, vtk_xy0(real(w.prim.u), real(w.prim.v))},
                   {"free_surface", 1, fs}};
  pd.scalars = "pressure";
  pd.vectors = "velocity";
  pd.field_data = time_fields(step, time);
  return vtp_polydata(pd, VtkEncoding::base64);
}

std::string body_vtp(const ParticleState& s, const Solids& solids, long step, double time) {
  VtkPolyData pd;
  std::vector<std::int32_t> index;
  std::vector<double> radius, theta_e, centre, velocity;
  for (std::size_t k = 0; k < solids.discs.size(); ++k) {
    const double cx = s.body[4 * k], cy = s.body[4 * k + 1], r = solids.discs[k].radius;
    const auto first = static_cast<std::int64_t>(pd.n_points());
    std::vector<std::int64_t> ids;
    for (int j = 0; j < circle_segments; ++j) {
      const double a = 2.0 * std::numbers::pi * j / circle_segments;
      pd.points.insert(pd.points.end(), {cx + r * std::cos(a), cy + r * std::sin(a), 0.0});
      ids.push_back(first + j);
    }
    ids.push_back(first);  // closed
    pd.add_line(ids);
    index.push_back(static_cast<std::int32_t>(k));
    radius.push_back(r);
    theta_e.push_back(solids.discs[k].theta_e);
    centre.insert(centre.end(), {cx, cy, 0.0});
    velocity.insert(velocity.end(), {s.body[4 * k + 2], s.body[4 * k + 3], 0.0});
  }
  pd.cell_data = {{"body", 1, index}, {"radius", 1, radius}, {"theta_e", 1, theta_e},
                  {"centre", 3, centre}, {"velocity", 3, velocity}};
  pd.field_data = time_fields(step, time);
  return vtp_polydata(pd, VtkEncoding::base64);
}

std::string walls_vtp(const ParticleState& s, const Solids& solids, long step, double time) {
  // The region to draw: the particles' supports and the discs, stretched to each wall's point
  // nearest the fluid's centre (a wall some way off still shows), then widened by a quarter.
  Box fluid;
  for (int i = 0; i < s.size(); ++i) fluid.add(s.x[i], s.y[i], s.R[i]);
  for (std::size_t k = 0; k < solids.discs.size(); ++k)
    fluid.add(s.body[4 * k], s.body[4 * k + 1], solids.discs[k].radius);
  const Vec2 c = fluid.centre();
  Box box = fluid;
  for (const Wall& wall : solids.walls) {
    const Vec2 q = c - (c - wall.point).dot(wall.normal) * wall.normal;
    box.add(q.x(), q.y());
  }
  const double margin = 0.25 * std::max(box.x1 - box.x0, box.y1 - box.y0);
  box.add(box.x0 - margin, box.y0 - margin);
  box.add(box.x1 + margin, box.y1 + margin);

  VtkPolyData pd;
  std::vector<std::int32_t> index, free_slip;
  std::vector<double> normal, theta_e;
  for (std::size_t b = 0; b < solids.walls.size(); ++b) {
    const auto seg = wall_segment(solids, b, box, c);
    if (!seg) continue;
    const auto first = static_cast<std::int64_t>(pd.n_points());
    pd.points.insert(pd.points.end(), {seg->first.x(), seg->first.y(), 0.0, seg->second.x(), seg->second.y(), 0.0});
    pd.add_line({first, first + 1});
    const Wall& wall = solids.walls[b];
    index.push_back(static_cast<std::int32_t>(b));
    normal.insert(normal.end(), {wall.normal.x(), wall.normal.y(), 0.0});
    theta_e.push_back(wall.theta_e);
    free_slip.push_back(wall.slip() ? 1 : 0);
  }
  pd.cell_data = {{"wall", 1, index}, {"normal", 3, normal}, {"theta_e", 1, theta_e}, {"free_slip", 1, free_slip}};
  pd.field_data = time_fields(step, time);
  return vtp_polydata(pd, VtkEncoding::base64);
}

std::string part_file(const std::string& particles_file, const std::string& part) {
  const std::string ext = ".vtp";
  const bool vtp = particles_file.size() >= ext.size() && particles_file.ends_with(ext);
  return (vtp ? particles_file.substr(0, particles_file.size() - ext.size()) : particles_file) + "_" + part + ext;
}

std::vector<PvdEntry> pvd_entries(const std::vector<std::pair<double, std::string>>& snapshots, bool body,
                                  bool walls) {
  std::vector<PvdEntry> out;
  for (const auto& [t, file] : snapshots) {
    out.push_back({t, 0, file, "particles"});
    if (!file.starts_with("snap_") || !file.ends_with(".vtp")) continue;  // unstable.vtp: particles only
    if (body) out.push_back({t, 1, part_file(file, "body"), "body"});
    if (walls) out.push_back({t, 2, part_file(file, "walls"), "walls"});
  }
  return out;
}

std::string mach_warning(double mach, double t, long step, double c0) {
  // The sound speed that brings M to the bound at this speed, rounded up to 3 significant digits.
  const double need = c0 * mach / mach_bound;
  const double unit = std::pow(10.0, std::floor(std::log10(need)) - 2);
  const double raise_to = std::ceil(need / unit * (1 - 1e-12)) * unit;
  return fmt::format("warning: Mach number {:.3g} at t = {:.6g} s (step {}) passes {}, the bound of the weakly "
                     "compressible model (density varies by ~M^2 = {:.2g}%): raise fluid.c0 from {:.6g} to at least "
                     "{:.3g} m/s (M <= {} at this step's speed; Mach_max in history.csv gives the run's largest)",
                     mach, t, step, mach_bound, 100.0 * mach * mach, c0, raise_to, mach_bound);
}

namespace {

// The generic columns, in their order; the probes' stand among them (ProbeColumn::after).
constexpr const char* generic_columns[] = {"t", "dt", "dt_limiter", "KE", "max_speed", "Mach_max", "R",
                                           "n_free_surface", "centroid_x", "centroid_y", "momentum_x", "momentum_y",
                                           "angular_momentum", "mass", "K_star", "D_moment", "V_drift", "wall_time"};

// Body columns, written when the scene has a [body].
constexpr const char* body_columns[] = {"body_x", "body_y", "body_u", "body_v", "body_Fx", "body_Fy", "body_contacts"};

// The table's columns in order, each with where its value comes from: >= 0 the generic value
// of that index (history_values), < 0 the probe value -1 - k.
struct HistoryLayout {
  std::vector<std::string> names;
  std::vector<int> from;
};

HistoryLayout history_layout(const std::vector<ProbeColumn>& probe, bool body) {
  HistoryLayout l;
  for (const char* c : generic_columns) l.names.push_back(c);
  if (body) l.names.insert(l.names.end(), std::begin(body_columns), std::end(body_columns));
  for (std::size_t k = 0; k < l.names.size(); ++k) l.from.push_back(static_cast<int>(k));
  for (std::size_t k = 0; k < probe.size(); ++k) {
    const auto at = std::find(l.names.begin(), l.names.end(), probe[k].after);
    if (at == l.names.end())
      throw std::logic_error(fmt::format("probe column '{}' after no column '{}'", probe[k].name, probe[k].after));
    const auto pos = at - l.names.begin() + 1;
    l.names.insert(l.names.begin() + pos, probe[k].name);
    l.from.insert(l.from.begin() + pos, -1 - static_cast<int>(k));
  }
  return l;
}

// The history table's columns and '#' lines, without rows.
CsvTable history_head(const HistoryLayout& l, const std::vector<std::string>& provenance,
                      const std::vector<std::string>& notes, bool body) {
  CsvTable t;
  for (const std::string& c : l.names)
    t.column(c, c == "dt_limiter" || c == "n_free_surface" ? CsvTable::Kind::integer : CsvTable::Kind::real);
  for (const auto& p : provenance) t.comment(p);
  if (body)
    t.comment("body_x, body_y [m], body_u, body_v [m/s]: centre and velocity of the disc; body_Fx, body_Fy: fluid "
              "force on it [N/m] (pressure incl. hydrostatic, shear, capillary); body_contacts: contact points");
  t.comment("dt_limiter: 0 acoustic, 1 viscous, 2 capillary, 3 gravity, 4 end_time, 5 body");
  for (const auto& n : notes) t.comment(n);
  return t;
}

// One history row's generic values, in the order of generic_columns and body_columns.
std::vector<double> history_values(const HistoryRow& h, bool body) {
  const Diagnostics& d = h.d;
  std::vector<double> v{h.t, h.dt, double(static_cast<int>(h.limiter)), d.KE, d.max_speed, d.Mach_max, d.R_drop,
                        double(d.n_free_surface), d.centroid.x(), d.centroid.y(), d.momentum.x(), d.momentum.y(),
                        d.angular_momentum, d.mass, d.K_star, d.D_moment, d.V_drift, h.wall};
  if (body)
    for (double x : {h.body_centre.x(), h.body_centre.y(), h.body_velocity.x(), h.body_velocity.y(),
                     h.body_force.x(), h.body_force.y(), double(h.body_contacts)})
      v.push_back(x);
  return v;
}

}  // namespace

CsvTable history_table(const std::vector<HistoryRow>& rows, const std::vector<std::string>& provenance,
                       const std::vector<ProbeColumn>& probe_columns, const std::vector<std::string>& probe_notes,
                       bool body) {
  const HistoryLayout l = history_layout(probe_columns, body);
  CsvTable t = history_head(l, provenance, probe_notes, body);
  std::vector<double> row(l.names.size());
  for (const HistoryRow& h : rows) {
    const std::vector<double> generic = history_values(h, body);
    for (std::size_t k = 0; k < row.size(); ++k)
      row[k] = l.from[k] >= 0 ? generic[l.from[k]] : h.probe.at(static_cast<std::size_t>(-1 - l.from[k]));
    t.row(row);
  }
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

// summary.json's "final": the last diagnostics, with the wall distance when the scene has solids.
nlohmann::json final_json(const RunResult& res, bool solids) {
  const Diagnostics& d = res.final;
  nlohmann::json f = {{"t", res.t_final}, {"R_drop", d.R_drop}, {"Mach_max", d.Mach_max}, {"mass", d.mass},
                      {"momentum", {d.momentum.x(), d.momentum.y()}}, {"angular_momentum", d.angular_momentum},
                      {"n_free_surface", d.n_free_surface}, {"V_drift", d.V_drift}};
  if (solids) f["min_wall_distance"] = d.min_wall_distance;
  return f;
}

// The body and gravity entries, for the scenes that have them.
void add_body_entries(const SummarySource& src, nlohmann::json& j) {
  if (src.body) {
    const HistoryRow& hb = src.last;
    j["body"] = {{"centre", {hb.body_centre.x(), hb.body_centre.y()}},
                 {"velocity", {hb.body_velocity.x(), hb.body_velocity.y()}},
                 {"force", {hb.body_force.x(), hb.body_force.y()}}, {"contacts", hb.body_contacts}};
  }
  if (src.cfg.gravity.enabled()) j["hydrostatic_datum"] = src.cfg.gravity.hydro.datum();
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
  j["final"] = final_json(res, src.solids);
  const PhaseTimers& tm = res.timers;
  j["timers"] = {{"neighbours", tm.neighbours}, {"geometry", tm.geometry}, {"fluxes", tm.fluxes},
                 {"surface_tension", tm.surface_tension}, {"integration", tm.integration}, {"output", tm.output}};
  add_body_entries(src, j);
  add_probe_summaries(res.probes, src.last, j);
  return j;
}

Progress::Progress(bool quiet, double t_end) : quiet_(quiet), tty_(isatty(fileno(stderr))), t_end_(t_end) {}

void Progress::update(long step, double t, double dt, DtLimiter lim,
                      const std::vector<std::pair<std::string, double>>& probes, double umax, double wall,
                      long psteps) {
  if (quiet_) return;
  const double frac = t / t_end_;
  if (!tty_ && frac < next_) return;
  next_ = std::floor(frac * 10.0 + 1.0) / 10.0;
  const double eta = frac > 0 ? wall * (1.0 - frac) / frac : 0.0;
  std::string values;
  for (const auto& [label, v] : probes) values += fmt::format("  {} {:.3e}", label, v);
  std::fprintf(stderr, "%sstep %ld  t/t_end %.3f  dt %.3g (%s)%s  |u|max %.3e  ETA %.0fs  %.3g p-steps/s%s",
               tty_ ? "\r" : "", step, frac, dt, to_string(lim), values.c_str(), umax, eta,
               wall > 0 ? psteps / wall : 0.0, tty_ ? "   " : "\n");
  open_ = tty_;
}

void Progress::done() {
  if (!quiet_ && tty_) std::fprintf(stderr, "\n");
  open_ = false;
}

void Progress::break_line() {
  if (open_) std::fprintf(stderr, "\n");
  open_ = false;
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
