// Square drop on a wall spreading or retracting to its equilibrium contact angle (paper section
// IV.C, Figs. 14-15): the angle measured by a circle fit against theta_e (Young, eqs. 16-17), an
// angle sweep, the kinetic-energy decay, mass, wall impermeability and symmetry; and the same drop
// on a fixed disc, the adhesion model on a curved wall (harness/disc_drop.hpp).
// Gates: verification/cases/contact_angle/gates.toml; how and why: verification/cases/contact_angle/README.md.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "fvpm/probe_at_rest.hpp"
#include "fvpm/probe_contact_angle.hpp"
#include "fvpm/setup.hpp"
#include "fvpm/simulation.hpp"
#include "harness/case.hpp"
#include "harness/disc_drop.hpp"
#include "harness/drop_data.hpp"
#include "harness/table.hpp"
#include "harness/workers.hpp"

using namespace fvpm;
using namespace fvpm::verify;

namespace {

// Oh = mu / sqrt(rho sigma L). 0.1 damps the spreading oscillation within ~2 t* (measured:
// Oh = 0.025 still rings at t* = 9, Oh = 0.05 settles by t* ~ 3, Oh = 0.1 by t* ~ 2.2, all at
// L/dx = 20; README.md, "Parameters the paper leaves open").
constexpr double Oh = 0.1;

// The runs to rest (README.md, "Drops that come to rest"): L/dx = 25, Lagrangian, four angles, each
// ended by the rest criterion [probe.at_rest] (KE* <= 1e-12, the paper's Fig. 15 level, held for one
// t*) or at the cap, the slowest measured approach (80 deg, README.md) with 20% room. The angle gate
// reads the last rest_window_t of each run.
constexpr int rest_L_over_dx = 25;
constexpr double rest_KE_star = 1e-12;
constexpr double rest_cap_t = 110.0;
constexpr double rest_window_t = 10.0;
const double rest_angles[] = {60.0, 80.0, 110.0, 135.0};

struct AngleRun {
  double theta_e = 0;
  int L_over_dx = 0;
  double t_end_star = 0;
  RunResult r;
  double tau = 1;     // t* unit: tau_nominal [s]
  std::string error;  // non-empty: the run stopped (instability, wall crossing)
  double shift = 0;  // particle shifting speed U_s in units of sqrt(sigma / (rho L)) (shifting.hpp); 0 = Lagrangian
  bool on_disc = false;  // the drop rests on a fixed disc instead of the floor (disc_scene)
  bool to_rest = false;  // ended by the rest criterion [probe.at_rest], t_end_star the cap
  Disc body;             // that disc
  DiscDropAngle disc;    // its angle, measured at the end
};

// The drop on a disc (harness/disc_drop.hpp): the disc's radius is the drop's side L, so its
// tangent turns by dx / r = 2.3 deg per particle spacing at L/dx = 25 (1.1 at 50), and its top is at
// y = 0 like the floor's.
constexpr double disc_radius_over_L = 1.0;

// The sweep runs with particle shifting at U_s = 1 sqrt(sigma / (rho L)) (the capillary speed):
// Lagrangian transport cannot follow the spreading to 30-45 deg (the wall row stretches and opens
// vapour gaps) and settles ~3 deg low at 150 deg; README.md, "Particle shifting in the sweep".
constexpr double sweep_shift = 1.0;
constexpr double sweep_t_star = 11.5;  // 30 deg takes longest: 29.6 deg at t* = 10.8 (measured)
constexpr int sweep_L_over_dx = 20;
constexpr int extreme_obtuse_L_over_dx = 40;  // the 165 deg run (extreme wetting)

std::string tag(int L_over_dx, double theta_e) { return fmt::format("Ldx{}_theta{}", L_over_dx, theta_e); }

std::mutex print_mutex;

std::string run_tag(const AngleRun& a) {
  return (a.on_disc ? "disc_" : a.to_rest ? "rest_" : "") + tag(a.L_over_dx, a.theta_e);
}

Disc disc_of(const Scene& s) {
  Disc d;
  d.centre = Vec2(s.body.centre_x, s.body.centre_y);
  d.radius = s.body.radius;
  d.theta_e = s.body.theta_e;
  return d;
}

// The floor replaced by a fixed disc under the drop (prescribed at rest: body.density = 0), the
// drop a lattice that fills the square down to the disc, from `cloud`. No floor: its contact-angle
// probe is off (measure_disc_drop_angle measures against the disc).
void disc_scene(Scene& s, const AngleRun& a, const std::filesystem::path& cloud) {
  s.walls.clear();
  s.drop.on_wall = -1;
  s.probe.contact_angle.enabled = false;
  s.body.radius = disc_radius_over_L * s.drop.L;
  s.body.centre_x = s.drop.centre_x;
  s.body.centre_y = -s.body.radius;
  s.body.density = 0.0;
  s.body.theta_e = a.theta_e;
  write_disc_drop_cloud(cloud, disc_of(s), s.drop.L, a.L_over_dx, s.fluid.rho0);
  s.initial.from = cloud.string();
}

void print_run(const AngleRun& a) {
  std::lock_guard<std::mutex> lock(print_mutex);
  if (!a.error.empty())
    std::printf("  contact_angle: L/dx = %d, theta_e = %g: STOPPED: %s\n", a.L_over_dx, a.theta_e, a.error.c_str());
  else if (a.on_disc)
    std::printf("  contact_angle: on a disc, L/dx = %d, theta_e = %g: theta = %.3f (circle fit, %d points, rms %.2e), "
                "KE* = %.3e, %ld steps, %.1f s\n",
                a.L_over_dx, a.theta_e, a.disc.ok ? a.disc.theta : NAN, a.disc.fit_points, a.disc.fit_rms,
                a.r.final_value("KE_star"), a.r.steps, a.r.wall_seconds);
  else {
    const ContactAngle& c = final_contact_angle(a.r);
    std::printf("  contact_angle: L/dx = %d, theta_e = %g: theta = %.3f (hb %.3f, area %.3f, paper-like %.3f), "
                "KE* = %.3e, %ld steps, %.1f s\n",
                a.L_over_dx, a.theta_e, c.theta, c.theta_hb, c.theta_area, c.theta_d, a.r.final_value("KE_star"),
                a.r.steps, a.r.wall_seconds);
  }
  std::fflush(stdout);
}

void run_angle(CaseContext& ctx, AngleRun& a) {
  Scene s = load_scene(FVPM_SOURCE_DIR "/verification/cases/contact_angle/contact_angle.toml");
  s.drop.L_over_dx = a.L_over_dx;
  s.walls.at(0).theta_e = a.theta_e;
  s.fluid.mu = Oh * std::sqrt(s.fluid.rho0 * s.fluid.sigma * s.drop.L);
  a.tau = tau_nominal(s);
  s.run.t_end = a.t_end_star * a.tau;
  s.run.name = "contact_angle_" + run_tag(a);
  s.run.threads = 1;  // one run per worker (run_all)
  s.transport.shift_speed = a.shift * std::sqrt(s.fluid.sigma / (s.fluid.rho0 * s.drop.L));
  if (a.to_rest) {
    s.probe.at_rest.enabled = true;
    s.probe.at_rest.KE_star = rest_KE_star;
    s.probe.at_rest.hold = a.tau;
  }
  RunOptions opt;
  opt.out_dir = ctx.data_dir() / "runs" / run_tag(a);
  opt.quiet = true;
  if (a.on_disc) {
    std::filesystem::create_directories(opt.out_dir);
    disc_scene(s, a, opt.out_dir / "initial.csv");
    a.body = disc_of(s);
  }
  validate_scene(s);
  try {
    a.r = run_simulation(s, opt);
    // Fit points from 2 dx off the disc, as the solver's floor measurement leaves out 2 dx.
    if (a.on_disc) a.disc = measure_disc_drop_angle(a.r.state, a.body, 2.0 * s.drop.L / a.L_over_dx);
  } catch (const std::exception& e) {
    a.error = e.what();
  }
  print_run(a);
}

// Runs on the tiers' two cores, one thread each (results do not depend on the thread count or on
// which worker takes a run), each worker taking the next run in the order given.
void run_all(CaseContext& ctx, std::vector<AngleRun*> runs) {
  run_on_workers(runs, tier_workers, [&](AngleRun& a) { run_angle(ctx, a); });
}

double angle_error(const AngleRun& a) {
  if (!a.error.empty() || !final_contact_angle(a.r).ok) return NAN;
  return std::abs(final_contact_angle(a.r).theta - a.theta_e);
}

// Worst values over the whole history of a run.
struct Checks {
  double mass = 0;             // max |M - M0| / M0
  double min_wall = INFINITY;  // min centre distance from the wall / dx
  double asymmetry = 0;        // max |base_mid - centre_x| / L over rows with a measured base
};
void add_checks(Checks& c, const AngleRun& a) {
  if (!a.error.empty() || a.r.history.empty()) {
    c.mass = c.asymmetry = NAN;
    c.min_wall = -1;
    return;
  }
  const double M0 = a.r.history.front().d.mass, dx = 1.0 / a.L_over_dx;  // L = 1, centre_x = 0
  for (const HistoryRow& h : a.r.history) {
    c.mass = std::max(c.mass, std::abs(h.d.mass - M0) / M0);
    c.min_wall = std::min(c.min_wall, h.d.min_wall_distance / dx);
    const double base_mid = a.r.value(h, "base_mid");  // NaN where the measurement failed
    if (!std::isnan(base_mid)) c.asymmetry = std::max(c.asymmetry, std::abs(base_mid));
  }
}

Rows shape_rows(const AngleRun& a) {
  Rows rows;
  const ParticleState& s = a.r.state;
  for (int i = 0; i < s.size(); ++i) rows.push_back({s.x[i], s.y[i], double(a.r.geometry.free_surface[i]), s.R[i]});
  return rows;
}

// The fitted circle above the wall (y >= 0), for the figure.
Rows circle_rows(const AngleRun& a) {
  Rows rows;
  const ContactAngle& c = final_contact_angle(a.r);
  for (int k = 0; k <= 720; ++k) {
    const double t = 2.0 * std::numbers::pi * k / 720.0;
    const double x = c.t_c + c.R_c * std::cos(t), y = c.y_c + c.R_c * std::sin(t);
    rows.push_back({x, y >= 0 ? y : NAN});
  }
  return rows;
}

Rows history_rows(const AngleRun& a) {
  Rows rows;
  const RunResult& r = a.r;
  for (const HistoryRow& h : r.history)  // the angle columns are NaN where the measurement failed
    rows.push_back({h.t / a.tau, r.value(h, "KE_star"), r.value(h, "theta"), r.value(h, "theta_hb"),
                    r.value(h, "theta_area"), r.value(h, "theta_d"), r.value(h, "base_width"),
                    h.d.min_wall_distance * a.L_over_dx});
  return rows;
}

std::string angle_gate(const char* what, double theta_e) { return fmt::format("{}_{}", what, theta_e); }

// The case's runs by role.
struct AngleRuns {
  std::vector<AngleRun> fine, coarse, sweep, rest, extreme, disc, disc_fine;
};

AngleRun angle_run(double theta_e, int L_over_dx, double t_end_star, double shift = 0.0, bool on_disc = false) {
  AngleRun a;
  a.theta_e = theta_e;
  a.L_over_dx = L_over_dx;
  a.t_end_star = t_end_star;
  a.shift = shift;
  a.on_disc = on_disc;
  return a;
}
AngleRun disc_run(double theta_e, int L_over_dx, double t_end_star) { return angle_run(theta_e, L_over_dx, t_end_star, 0.0, true); }

AngleRuns plan(bool quick) {
  AngleRuns r;
  // Main runs: the paper's two angles at its resolution (L/dx = 50) and at 25; quick tier: a
  // hydrophilic/hydrophobic pair at L/dx = 12, which a swapped angle or a sign error in eq. (17)
  // moves by tens of degrees. End times from the measured settling (README.md, "Parameters the paper
  // leaves open").
  // On a disc (the adhesion model on a curved wall): the same angles and resolutions.
  if (quick) {
    for (double th : {60.0, 120.0}) r.coarse.push_back(angle_run(th, 12, 3.0));
    for (double th : {60.0, 120.0}) r.disc.push_back(disc_run(th, 12, 3.0));
    return r;
  }
  // At L/dx = 50 the 110 deg drop on the disc still rings at the floor's t* = 3 (110.86 deg, swinging
  // between 109.3 and 110.3 until t* ~ 5) and settles within 0.05 deg of 110.0 from t* = 5.25 to 7.5
  // (README.md, "On a disc"): t* = 6.
  for (double th : {80.0, 110.0}) r.disc_fine.push_back(disc_run(th, 50, 6.0));
  for (double th : {80.0, 110.0}) r.disc.push_back(disc_run(th, 25, 4.0));
  for (double th : {80.0, 110.0}) r.fine.push_back(angle_run(th, 50, 3.0));
  for (double th : {80.0, 110.0}) r.coarse.push_back(angle_run(th, 25, 4.0));
  for (double th : {30.0, 45.0, 60.0, 90.0, 120.0, 135.0, 150.0})
    r.sweep.push_back(angle_run(th, sweep_L_over_dx, sweep_t_star, sweep_shift));
  // To rest (KE* below 1e-12, paper Fig. 15). Once the contact line has settled KE* decays
  // exponentially but slowly (the free-surface particles drifting toward equal spacing).
  for (double th : rest_angles) {
    r.rest.push_back(angle_run(th, rest_L_over_dx, rest_cap_t));
    r.rest.back().to_rest = true;
  }
  // Extreme wetting (verification/cases/stability/README.md, "Extreme wetting"), with the sweep's
  // shifting: at 15 deg the drop spreads to a film ~6 particles thick, 3.8 deg high at t* = 20. At
  // 165 deg the base is a quarter of the drop radius; it needs L/dx = 40 (8 and 5 deg low at 20, 30).
  r.extreme.push_back(angle_run(165.0, extreme_obtuse_L_over_dx, 20.0, sweep_shift));
  r.extreme.push_back(angle_run(15.0, sweep_L_over_dx, 20.0, sweep_shift));
  return r;
}

// Every run on the two workers, longest first (measured wall times, README.md "Tiers and cost"), so
// that they finish together: one thread per run gives the L/dx = 50 runs 2 x 1 cores instead of
// 1 x 2, which OpenMP at 2,500 particles turns into 1.7x (reference/cost.md, section 5).
void run_plan(CaseContext& ctx, AngleRuns& r) {
  std::vector<AngleRun*> runs;
  for (auto* set : {&r.rest, &r.extreme, &r.disc_fine, &r.fine, &r.coarse, &r.disc, &r.sweep})
    for (auto& a : *set) runs.push_back(&a);
  run_all(ctx, runs);
}

// The main runs (fine, coarse) in the order the report reads them.
std::vector<const AngleRun*> main_runs(const AngleRuns& r) {
  std::vector<const AngleRun*> mains;
  for (auto* set : {&r.fine, &r.coarse})
    for (const auto& a : *set) mains.push_back(&a);
  return mains;
}

const std::vector<std::string> hist_cols = {"t_star", "KE_star", "theta", "theta_hb", "theta_area", "theta_d",
                                            "base_width", "min_wall_distance_over_dx"};

// Shapes, fitted circles, histories and the summary of the main runs.
void write_main_tables(CaseContext& ctx, const std::vector<const AngleRun*>& mains) {
  std::vector<Rows> shapes, circles, hist;
  std::vector<std::string> names;
  Rows summary;
  for (const AngleRun* a : mains) {
    if (!a->error.empty()) continue;
    shapes.push_back(shape_rows(*a));
    circles.push_back(circle_rows(*a));
    hist.push_back(history_rows(*a));
    names.push_back(tag(a->L_over_dx, a->theta_e));  // gnuplot index name, e.g. Ldx50_theta80
    const ContactAngle& c = final_contact_angle(a->r);
    summary.push_back({double(a->L_over_dx), a->theta_e, c.theta, c.theta - a->theta_e, c.theta_hb, c.theta_area,
                       c.theta_d, a->r.final_value("KE_star"), a->t_end_star, a->r.wall_seconds});
  }
  write_blocks(ctx.data_dir() / "shapes.dat", {"x", "y", "free_surface", "R"}, shapes, {"L = 1 m, wall y = 0"}, names);
  write_blocks(ctx.data_dir() / "circles.dat", {"x", "y"}, circles, {"fitted circle, y < 0 as NaN"}, names);
  write_blocks(ctx.data_dir() / "history.dat", hist_cols, hist, {fmt::format("Oh = {}", Oh)}, names);
  write_table(ctx.data_dir() / "summary.dat",
              {"L_over_dx", "theta_e", "theta", "error", "theta_hb", "theta_area", "theta_d", "KE_star_final",
               "t_end_star", "wall_seconds"},
              summary, {"angles in degrees; theta: circle fit (the gated measurement)"});
}

// The sweep's and the extreme angles' final angles, and their histories.
void write_sweep_tables(CaseContext& ctx, const AngleRuns& r) {
  std::vector<Rows> sweep_hist;
  std::vector<std::string> sweep_names;
  auto angle_rows = [&](const std::vector<AngleRun>& runs) {
    Rows rows;
    for (const AngleRun& a : runs) {
      if (!a.error.empty()) continue;
      const ContactAngle& c = final_contact_angle(a.r);
      rows.push_back({a.theta_e, c.theta, c.theta - a.theta_e, c.theta_hb, c.theta_area, c.theta_d,
                      a.r.final_value("KE_star"), a.t_end_star});
      sweep_hist.push_back(history_rows(a));
      sweep_names.push_back("sweep_" + tag(a.L_over_dx, a.theta_e));
    }
    return rows;
  };
  const std::vector<std::string> angle_cols = {"theta_e", "theta",    "error",         "theta_hb",
                                               "theta_area", "theta_d", "KE_star_final", "t_end_star"};
  const Rows sw = angle_rows(r.sweep), ex = angle_rows(r.extreme);
  const std::string shift_note = fmt::format("L/dx = {}, Oh = {}, particle shifting U_s = {} sqrt(sigma / (rho L))",
                                             sweep_L_over_dx, Oh, sweep_shift);
  if (!sw.empty()) write_table(ctx.data_dir() / "sweep.dat", angle_cols, sw, {shift_note});
  if (!ex.empty())
    write_table(ctx.data_dir() / "extreme.dat", angle_cols, ex,
                {fmt::format("extreme wetting; as the sweep, but 165 deg at L/dx = {}; {}",
                             extreme_obtuse_L_over_dx, shift_note)});
  if (!sweep_hist.empty()) write_blocks(ctx.data_dir() / "sweep_history.dat", hist_cols, sweep_hist, {}, sweep_names);
}

// The fitted circle outside the disc (NaN inside), for the figure. It starts and ends facing the
// disc's centre, so that the part inside the disc is at both ends and a plotted line has no chord.
Rows disc_circle_rows(const AngleRun& a) {
  const Disc& d = a.body;
  const Vec2 to_disc = d.centre - a.disc.centre;
  const double t0 = std::atan2(to_disc.y(), to_disc.x());
  Rows rows;
  for (int k = 0; k <= 720; ++k) {
    const double t = t0 + 2.0 * std::numbers::pi * k / 720.0;
    const Vec2 p = a.disc.centre + a.disc.R_c * Vec2(std::cos(t), std::sin(t));
    rows.push_back({p.x(), (p - d.centre).norm() >= d.radius ? p.y() : NAN});
  }
  return rows;
}

// The drops on a disc: disc.dat, and their final shapes and fitted circles (disc_shapes.dat,
// disc_circles.dat; blocks disc_Ldx<N>_theta<deg>).
void write_disc_table(CaseContext& ctx, const AngleRuns& r) {
  Rows rows;
  std::vector<Rows> shapes, circles;
  std::vector<std::string> names;
  for (const auto* set : {&r.disc_fine, &r.disc})
    for (const AngleRun& a : *set) {
      if (a.error.empty()) {
        shapes.push_back(shape_rows(a));
        circles.push_back(a.disc.ok ? disc_circle_rows(a) : Rows{{NAN, NAN}});
        names.push_back(run_tag(a));
      }
      const bool ok = a.error.empty() && a.disc.ok;
      rows.push_back({double(a.L_over_dx), a.theta_e, ok ? a.disc.theta : NAN, ok ? a.disc.theta - a.theta_e : NAN,
                      ok ? a.disc.R_c : NAN, ok ? a.disc.fit_rms : NAN, double(a.disc.fit_points),
                      a.error.empty() ? a.r.final_value("KE_star") : NAN, a.t_end_star, a.r.wall_seconds});
    }
  write_table(ctx.data_dir() / "disc.dat",
              {"L_over_dx", "theta_e", "theta", "error", "R_c", "fit_rms", "fit_points", "KE_star_final", "t_end_star",
               "wall_seconds"},
              rows,
              {fmt::format("drop of side L on a fixed disc of radius {} L with its top at y = 0, no gravity, Oh = {}; "
                           "theta: circle fit to the free surface from 2 dx off the disc, against the disc's circle",
                           disc_radius_over_L, Oh)});
  const std::string note = fmt::format("L = 1 m, disc of radius {} L, its top at y = 0", disc_radius_over_L);
  write_blocks(ctx.data_dir() / "disc_shapes.dat", {"x", "y", "free_surface", "R"}, shapes, {note}, names);
  write_blocks(ctx.data_dir() / "disc_circles.dat", {"x", "y"}, circles, {note + "; fitted circle, inside the disc as NaN"},
               names);
}

double disc_angle_error(const AngleRun& a) {
  return a.error.empty() && a.disc.ok ? std::abs(a.disc.theta - a.theta_e) : NAN;
}

// What a run to rest shows.
struct Rest {
  bool reached = false;     // the rest criterion held (the run ended there)
  double t_rest = NAN;      // t* when it held
  double window_err = NAN;  // max |theta - theta_e| over the run's last rest_window_t [deg]
  double drift = NAN;       // |theta(end) - theta(end - 1 t*)| [deg per t*]
  double base_drift = NAN;  // max |base midpoint| over the run / dx
  int rearrangements = 0;   // changes of n_free_surface after the spreading (t* > rest_window_t)
};

Rest rest_of(const AngleRun& a) {
  Rest out;
  if (!a.error.empty() || a.r.history.empty()) return out;
  const RunResult& r = a.r;
  const auto* probe = find_probe<AtRestProbe>(r);
  out.reached = probe && probe->reached();
  if (out.reached) out.t_rest = probe->t_reached() / a.tau;
  const double t_end = r.history.back().t / a.tau, theta_end = r.final_value("theta");
  out.window_err = out.base_drift = 0.0;
  int nfs = -1;
  for (const HistoryRow& h : r.history) {
    const double ts = h.t / a.tau, theta = r.value(h, "theta"), mid = r.value(h, "base_mid");
    if (ts >= t_end - rest_window_t) out.window_err = std::max(out.window_err, std::abs(theta - a.theta_e));
    if (ts >= t_end - 1.0 && std::isnan(out.drift)) out.drift = std::abs(theta_end - theta) / (t_end - ts);
    if (!std::isnan(mid)) out.base_drift = std::max(out.base_drift, std::abs(mid) * a.L_over_dx);
    if (ts > rest_window_t && nfs >= 0 && h.d.n_free_surface != nfs) ++out.rearrangements;
    nfs = h.d.n_free_surface;
  }
  if (std::isnan(theta_end)) out.window_err = NAN;  // a failed fit at the end is no measurement
  return out;
}

// The runs to rest: rest.dat, and their histories (rest_history.dat; blocks rest_theta<deg>).
void write_rest_tables(CaseContext& ctx, const AngleRuns& r) {
  if (r.rest.empty()) return;
  Rows rows;
  std::vector<Rows> hist;
  std::vector<std::string> names;
  for (const AngleRun& a : r.rest) {
    const Rest q = rest_of(a);
    const bool ok = a.error.empty();
    rows.push_back({a.theta_e, double(q.reached), q.t_rest, ok ? a.r.history.back().t / a.tau : NAN,
                    ok ? a.r.final_value("KE_star") : NAN, ok ? a.r.final_value("theta") : NAN, q.window_err, q.drift,
                    q.base_drift, double(q.rearrangements), a.r.wall_seconds});
    if (!ok) continue;
    Rows h;
    for (const HistoryRow& row : a.r.history)
      h.push_back({row.t / a.tau, a.r.value(row, "KE_star"), a.r.value(row, "theta") - a.theta_e,
                   double(row.d.n_free_surface)});
    hist.push_back(std::move(h));
    names.push_back(fmt::format("rest_theta{}", a.theta_e));
  }
  const std::string note = fmt::format("L/dx = {}, Oh = {}, Lagrangian; rest: KE* <= {:g} for one t*, cap t* = {:g}",
                                       rest_L_over_dx, Oh, rest_KE_star, rest_cap_t);
  write_table(ctx.data_dir() / "rest.dat",
              {"theta_e", "at_rest", "t_rest_star", "t_end_star", "KE_star_final", "theta_final", "window_err",
               "drift_per_t_star", "base_drift_over_dx", "rearrangements", "wall_seconds"},
              rows, {note, fmt::format("window_err: max |theta - theta_e| over the last {:g} t*", rest_window_t)});
  write_blocks(ctx.data_dir() / "rest_history.dat", {"t_star", "KE_star", "theta_minus_theta_e", "n_free_surface"}, hist,
               {note}, names);
}

void gate_rest(CaseContext& ctx, const AngleRuns& r) {
  for (const AngleRun& a : r.rest) {
    const Rest q = rest_of(a);
    ctx.gate(angle_gate("rest_theta_err_L25", a.theta_e), q.window_err);
    // The paper's angles come to rest; 60 and 135 deg are reported (README.md, "Drops that come to rest").
    if (a.theta_e == 80.0 || a.theta_e == 110.0)
      ctx.gate(angle_gate("rest_KE_star_L25", a.theta_e), a.error.empty() ? a.r.final_value("KE_star") : NAN);
  }
}

void gate(CaseContext& ctx, const AngleRuns& r, const std::vector<const AngleRun*>& mains) {
  for (const AngleRun& a : r.disc_fine) ctx.gate(angle_gate("disc_theta_err_L50", a.theta_e), disc_angle_error(a));
  for (const AngleRun& a : r.disc)
    ctx.gate(angle_gate(ctx.quick() ? "quick_disc_theta_err_L12" : "disc_theta_err_L25", a.theta_e), disc_angle_error(a));
  for (const AngleRun& a : r.fine) ctx.gate(angle_gate("theta_err_L50", a.theta_e), angle_error(a));
  for (const AngleRun& a : r.coarse)
    ctx.gate(angle_gate(ctx.quick() ? "quick_theta_err_L12" : "theta_err_L25", a.theta_e), angle_error(a));
  gate_rest(ctx, r);
  for (const AngleRun& a : r.sweep) ctx.gate(angle_gate("sweep_theta_err", a.theta_e), angle_error(a));
  for (const AngleRun& a : r.extreme) ctx.gate(angle_gate("extreme_theta_err", a.theta_e), angle_error(a));
  Checks main_checks, sweep_checks, rest_checks;
  for (const AngleRun* a : mains) add_checks(main_checks, *a);
  // Mass and wall distance over the runs to rest; their base drift is reported (rest.dat).
  for (const AngleRun& a : r.rest) add_checks(rest_checks, a);
  for (const AngleRun& a : r.sweep) add_checks(sweep_checks, a);
  Checks extreme_checks;  // mass and wall distance only: a 15 deg film drifts by ~1 dx
  for (const AngleRun& a : r.extreme) add_checks(extreme_checks, a);
  ctx.gate("mass", std::max({main_checks.mass, r.sweep.empty() ? 0.0 : sweep_checks.mass,
                             r.extreme.empty() ? 0.0 : extreme_checks.mass, r.rest.empty() ? 0.0 : rest_checks.mass}));
  ctx.gate("min_wall_distance", std::min({main_checks.min_wall, r.sweep.empty() ? INFINITY : sweep_checks.min_wall,
                                          r.extreme.empty() ? INFINITY : extreme_checks.min_wall,
                                          r.rest.empty() ? INFINITY : rest_checks.min_wall}));
  ctx.gate("base_asymmetry", main_checks.asymmetry);
  // Shifting rearranges the stretched lattice by an instability that round-off seeds, so the sweep's
  // base is not mirror-symmetric to round-off; its gate is a drift bound in particle spacings.
  if (!r.sweep.empty()) ctx.gate("sweep_base_drift_over_dx", sweep_checks.asymmetry * sweep_L_over_dx);
}

}  // namespace

FVPM_CASE(contact_angle, "square drop on a wall: contact angle by circle fit vs theta_e, sweep, KE decay") {
  AngleRuns runs = plan(ctx.quick());
  run_plan(ctx, runs);
  const std::vector<const AngleRun*> mains = main_runs(runs);
  write_main_tables(ctx, mains);
  write_sweep_tables(ctx, runs);
  write_disc_table(ctx, runs);
  write_rest_tables(ctx, runs);
  gate(ctx, runs, mains);
}
