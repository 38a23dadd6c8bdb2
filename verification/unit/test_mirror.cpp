// Symmetry lines (mirror.hpp) and free-slip walls: a half scene with mirror ghosts reproduces the
// mirrored whole scene, and so does a quarter scene on two lines; a free-slip wall takes no
// tangential momentum.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "fvpm/integrator.hpp"
#include "fvpm/neighbours.hpp"
#include "fvpm/setup.hpp"
#include "fvpm/simulation.hpp"
#include "test_runs.hpp"

using namespace fvpm;
using fvpm::test::impact_case_scene;
using fvpm::test::quiet_in_memory;

namespace {

// A cylinder impact in a 2.5 x 1.25 bath (the vella_impact set-up, coarse): whole, or the half
// x > 0. dx = 1/8 and every lattice coordinate are exact binary fractions, so the two lattices are
// bit-identical mirror images (a last-bit difference would be amplified through the lattice's
// tangent circle pairs, whose lens area grows as the square root of the overlap).
Scene impact(bool half) {
  Scene s = impact_case_scene();
  s.drop.L = half ? 1.25 : 2.5;
  s.drop.centre_x = half ? 0.625 : 0.0;
  s.drop.height = 1.25;
  s.drop.L_over_dx = half ? 10 : 20;
  s.walls.at(2).point_x = 1.25;
  if (half) {
    s.walls.erase(s.walls.begin() + 1);  // the left wall: the mirror line takes its place
    s.symmetry.enabled = true;
  } else {
    s.walls.at(1).point_x = -1.25;
  }
  s.body.radius = 0.25;
  s.body.centre_y = 1.625;
  s.body.velocity_y = -3.0;
  s.fluid.c0 = 36.0;
  s.run.max_steps = 300;
  validate_scene(s);
  return s;
}

}  // namespace

TEST_CASE("symmetry line: the half scene with mirror ghosts follows the mirrored whole", "[mirror]") {
  const RunResult h = run_simulation(impact(true), quiet_in_memory());
  const RunResult w = run_simulation(impact(false), quiet_in_memory());
  REQUIRE(h.steps == 300);
  REQUIRE(w.steps == 300);
  REQUIRE(2 * h.state.size() == w.state.size());
  // Lattice order: column a of the half is column a + 10 of the whole.
  const int rows = h.state.size() / 10;
  double dmax = 0;
  for (int i = 0; i < h.state.size(); ++i) {
    const int k = i + 10 * rows;
    dmax = std::max({dmax, std::abs(h.state.x[i] - w.state.x[k]), std::abs(h.state.y[i] - w.state.y[k])});
  }
  // The body's bottom is more than half its radius below the surface (y = 1.25), the menisci
  // attached, and every particle and the body are where the whole scene has them, to round-off
  // (measured: 9e-16 m, body 4e-15 m/s).
  CHECK(w.state.body[1] - 0.25 < 1.25 - 0.125);
  CHECK(dmax < 1e-12);
  CHECK(std::abs(h.state.body[1] - w.state.body[1]) < 1e-12);
  CHECK(std::abs(h.state.body[3] - w.state.body[3]) < 1e-12);
}

TEST_CASE("symmetry line: a particle on the wrong side is refused, naming symmetry.x", "[mirror]") {
  Scene s = impact(true);
  s.symmetry.x = 0.3;  // the lattice starts at x = 0.05
  s.body.centre_x = 0.3;
  CHECK_THROWS_WITH(run_simulation(s, quiet_in_memory()), Catch::Contains("symmetry.x"));
}

TEST_CASE("free-slip wall: no shear, so a layer sliding along it keeps its momentum", "[mirror][walls]") {
  for (const WallKind kind : {WallKind::free_slip, WallKind::no_slip}) {
    Scene scene;
    scene.drop.L_over_dx = 8;
    scene.drop.on_wall = 0;
    scene.walls.push_back({});
    Solids solids;
    solids.walls.push_back(Wall{Vec2(0, 0), Vec2(0, 1), 90.0, Vec2(0, 0), kind});
    ParticleState s = make_drop_lattice(scene);
    initialise_at_rest(s, solids, 1.0);
    for (int i = 0; i < s.size(); ++i) s.px[i] = 0.1 * s.m[i];
    PhysicsConfig cfg;
    cfg.viscous.mu = 0.05;
    Physics ph(cfg, solids);
    Integrator integ(2);
    StageWork w;
    PhaseTimers t;
    double P0 = 0, P = 0;
    for (int i = 0; i < s.size(); ++i) P0 += s.px[i];
    for (int k = 0; k < 50; ++k) {
      integ.begin_step(s, ph, w, t);
      DtLimiter lim;
      integ.finish_step(s, ph.stable_dt(s, w, lim), ph, w, t);
    }
    for (int i = 0; i < s.size(); ++i) P += s.px[i];
    if (kind == WallKind::free_slip) CHECK(P == Approx(P0).epsilon(1e-12));
    else CHECK(P < 0.99 * P0);
  }
}

namespace {

// Two columns of three particles at x = -+0.02 m heading for each other at 4 m/s across the
// vertical line (rows at y = -+0.02 m across the horizontal line): their supports (R = 0.125 m)
// pass through each other and they cross within the run. The whole pair, or the one on the
// modelled side alone with mirror ghosts, folded after each step as run_simulation does (the
// vertical line far to the left for the horizontal one: no ghosts across it). Returns the
// particles on the modelled side as (along, across the line), in order along it, and particle 0's
// coordinate across the line.
std::pair<std::vector<std::pair<double, double>>, double> crossing_pair(bool half, bool horizontal) {
  ParticleState s;
  for (double c : half ? std::vector<double>{0.02} : std::vector<double>{-0.02, 0.02})
    for (int b = 0; b < 3; ++b) {
      s.x.push_back(horizontal ? 0.1 * b : c);
      s.y.push_back(horizontal ? c : 0.1 * b);
    }
  const int n = s.size();
  s.resize(n);
  std::fill(s.R.begin(), s.R.end(), 0.125);
  const SymmetryLines lines = horizontal ? SymmetryLines{half, -5.0, half, 0.0} : SymmetryLines{half, 0.0};
  initialise_at_rest(s, Solids{}, 1.0, lines);
  std::vector<double>& across = horizontal ? s.y : s.x;
  std::vector<double>& p_across = horizontal ? s.py : s.px;
  for (int i = 0; i < n; ++i) p_across[i] = (across[i] > 0 ? -4.0 : 4.0) * s.m[i];
  PhysicsConfig cfg;
  cfg.viscous.mu = 0.01;
  cfg.mirror = lines;
  Physics ph(cfg, Solids{});
  Integrator integ(2);
  StageWork w;
  PhaseTimers t;
  for (int k = 0; k < 30; ++k) {
    integ.begin_step(s, ph, w, t);
    integ.finish_step(s, 1e-3, ph, w, t);
    if (half) fold_across_mirror(s, lines);
  }
  const std::vector<double>& along = horizontal ? s.x : s.y;
  std::vector<std::pair<double, double>> kept;
  for (int i = 0; i < n; ++i)
    if (across[i] > 0) kept.emplace_back(along[i], across[i]);
  std::sort(kept.begin(), kept.end());
  return {kept, across[0]};
}

// The half's particles are the whole's on the modelled side, to round-off, and they did cross:
// the whole scene's particle 0 started on the other side and ends on the modelled one; the half's
// particle 0 was folded (it is the mirror partner).
void check_crossing(bool horizontal) {
  const auto [h, h0] = crossing_pair(true, horizontal);
  const auto [w, w0] = crossing_pair(false, horizontal);
  REQUIRE(h.size() == 3);
  REQUIRE(w.size() == 3);
  double dmax = 0;
  for (std::size_t k = 0; k < h.size(); ++k)
    dmax = std::max({dmax, std::abs(h[k].first - w[k].first), std::abs(h[k].second - w[k].second)});
  CHECK(dmax < 1e-12);
  CHECK(w0 > 0.0);
  CHECK(h0 > 0.0);
}

}  // namespace

TEST_CASE("symmetry line: a particle that crosses it carries on as its mirror partner", "[mirror]") {
  check_crossing(false);
}

namespace {

// The quarter x > x0, y > y0 of a jittered lattice (spacing 0.1, R = 1.2 dx), and the whole cloud
// made of it and its three images, the quarter first: whole particle i < n is quarter particle i.
struct MirroredCloud {
  SymmetryLines lines{true, 0.3, true, -0.2};
  ParticleState quarter, whole;
};

ParticleState cloud_of(const std::vector<double>& x, const std::vector<double>& y, double R) {
  ParticleState s;
  s.x = x;
  s.y = y;
  s.resize(static_cast<int>(x.size()));
  std::fill(s.R.begin(), s.R.end(), R);
  return s;
}

MirroredCloud mirrored_cloud() {
  MirroredCloud c;
  const double dx = 0.1;
  std::mt19937_64 rng(7);
  auto jitter = [&] { return 0.3 * dx * (2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0); };
  std::vector<double> qx, qy;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 4; ++b) {
      qx.push_back(c.lines.x + (a + 0.5) * dx + jitter());
      qy.push_back(c.lines.y + (b + 0.5) * dx + jitter());
    }
  std::vector<double> wx = qx, wy = qy;
  for (Reflection r : c.lines.images())
    for (std::size_t i = 0; i < qx.size(); ++i) {
      wx.push_back(c.lines.reflect_x(r, qx[i]));
      wy.push_back(c.lines.reflect_y(r, qy[i]));
    }
  c.quarter = cloud_of(qx, qy, 1.2 * dx);
  c.whole = cloud_of(wx, wy, 1.2 * dx);
  return c;
}

// Sum over particle i's neighbour slots of beta_ij, and of |beta_ij|.
std::pair<Vec2, double> beta_sums(const ParticleState& s, const Geometry& g, int i) {
  NeighbourList nbr;
  build_neighbours(s.x, s.y, s.R, nbr);
  Vec2 sum(0, 0);
  double abs_sum = 0;
  for (int q = nbr.offset[i]; q < nbr.offset[i + 1]; ++q) {
    sum += g.beta[q];
    abs_sum += g.beta[q].norm();
  }
  return {sum, abs_sum};
}

// A square drop of laplace.toml at L/dx = 16 (dx = 1/16 and every lattice coordinate exact binary
// fractions: the whole lattice is bit-for-bit symmetric), whole or its quarter x > 0, y > 0.
Scene square_drop(bool quarter) {
  std::vector<std::string> sets = {"drop.L_over_dx=16", "run.max_steps=300", "output.history_every=10",
                                   "output.progress=false"};
  if (quarter) sets.insert(sets.end(), {"symmetry.enabled=true", "symmetry.horizontal=true"});
  return load_scene(std::string(FVPM_SOURCE_DIR) + "/verification/cases/laplace/laplace.toml", sets);
}

double relative(double a, double b) {
  const double scale = std::max(std::abs(a), std::abs(b));
  return scale > 0 ? std::abs(a - b) / scale : 0.0;
}

std::string scene_error(const std::vector<std::string>& sets) {
  try {
    parse_scene("[drop]\nL_over_dx = 16\n", "quarter.toml", sets);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("quarter: the geometry with ghosts on two lines is the mirrored whole cloud's", "[mirror]") {
  const MirroredCloud c = mirrored_cloud();
  Geometry gq, gw;
  compute_geometry_with_ghosts(c.quarter, Solids{}, c.lines, gq);
  compute_geometry_with_ghosts(c.whole, Solids{}, SymmetryLines{}, gw);
  MirrorGhosts ghosts;
  select_ghost_sources(c.quarter, c.lines, 0.2 * c.quarter.R[0], ghosts);  // the one-off margin
  ParticleState ext;
  extend_with_ghosts(c.quarter, c.lines, ghosts, ext);
  const int n = c.quarter.size();
  int exposed = 0;
  for (int i = 0; i < n; ++i) {
    CHECK(relative(gq.V[i], gw.V[i]) < 1e-13);
    CHECK((gq.E[i] - gw.E[i]).norm() < 1e-14);
    CHECK(gq.free_surface[i] == gw.free_surface[i]);
    exposed += gw.free_surface[i];
    const auto [sq, aq] = beta_sums(ext, gq, i);
    const auto [sw, aw] = beta_sums(c.whole, gw, i);
    CHECK((sq - sw).norm() < 1e-14);
    CHECK(relative(aq, aw) < 1e-13);
  }
  CHECK(exposed > 0);        // the outer edge: the free surface is there, not along the lines
  CHECK(exposed < n / 2);
  // Ghosts across x, across y and across both (the corner near (x0, y0)) all take part.
  for (Reflection r : {across_x, across_y, across_x | across_y})
    CHECK(std::count(ghosts.across.begin(), ghosts.across.end(), r) > 0);
}

// A half cloud graded as the impact baths are: four fine columns (spacing dx, R = 1.2 dx) along the
// line x = 0, then coarse ones (spacing 2 dx, R = 2.4 dx), jittered; and its mirrored whole.
std::pair<ParticleState, ParticleState> graded_half_and_whole() {
  const double dx = 0.1;
  std::mt19937_64 rng(11);
  auto jitter = [&] { return 0.2 * dx * (2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0); };
  ParticleState half;
  auto add = [&](double x, double y, double R) {
    half.resize(half.size() + 1);
    half.x.back() = x + jitter();
    half.y.back() = y + jitter();
    half.R.back() = R;
  };
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 8; ++b) add((a + 0.5) * dx, (b + 0.5) * dx, 1.2 * dx);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 4; ++b) add(4.0 * dx + (2 * a + 1) * dx, (2 * b + 1) * dx, 2.4 * dx);
  ParticleState whole = half;
  whole.resize(2 * half.size());
  for (int i = 0; i < half.size(); ++i) {
    whole.x[half.size() + i] = -half.x[i];
    whole.y[half.size() + i] = half.y[i];
    whole.R[half.size() + i] = half.R[i];
  }
  return {half, whole};
}

TEST_CASE("symmetry line: on a graded cloud the ghosts near the line alone give the whole's geometry", "[mirror]") {
  const auto [half, whole] = graded_half_and_whole();
  const SymmetryLines line{true, 0.0, false, 0.0};
  Geometry gh, gw;
  compute_geometry_with_ghosts(half, Solids{}, line, gh);
  compute_geometry_with_ghosts(whole, Solids{}, SymmetryLines{}, gw);
  MirrorGhosts ghosts;
  select_ghost_sources(half, line, 0.2 * 1.2 * 0.1, ghosts);  // the one-off margin: R_min / 5
  ParticleState ext;
  extend_with_ghosts(half, line, ghosts, ext);
  for (int i = 0; i < half.size(); ++i) {
    CHECK(relative(gh.V[i], gw.V[i]) < 1e-13);
    CHECK((gh.E[i] - gw.E[i]).norm() < 1e-14);
    CHECK(gh.free_surface[i] == gw.free_surface[i]);
    const auto [sh, ah] = beta_sums(ext, gh, i);
    const auto [sw, aw] = beta_sums(whole, gw, i);
    CHECK((sh - sw).norm() < 1e-14);
    CHECK(relative(ah, aw) < 1e-13);
  }
  // Only the fine columns whose images reach a real support (within ~2.3 dx of the line) are
  // ghosted; a band of 2 R_max (4.8 dx) would take all 32 fine particles.
  REQUIRE(!ghosts.src.empty());
  for (int k : ghosts.src) CHECK(half.x[k] < 2.5 * 0.1);
  CHECK(ghosts.size() < 32);
}

TEST_CASE("quarter: a quarter drop on two lines tracks the whole drop and reports the whole", "[mirror]") {
  const RunResult q = run_simulation(square_drop(true), quiet_in_memory());
  const RunResult w = run_simulation(square_drop(false), quiet_in_memory());
  REQUIRE(q.steps == 300);
  REQUIRE(w.steps == 300);
  REQUIRE(4 * q.state.size() == w.state.size());
  REQUIRE(q.history.size() == w.history.size());
  double worst = 0;
  for (std::size_t k = 0; k < q.history.size(); ++k) {
    const HistoryRow &a = q.history[k], &b = w.history[k];
    for (const auto& [x, y] : {std::pair(a.t, b.t), std::pair(a.d.KE, b.d.KE), std::pair(a.d.R_drop, b.d.R_drop),
                               std::pair(a.d.mass, b.d.mass), std::pair(a.d.max_speed, b.d.max_speed),
                               std::pair(a.d.p_mean, b.d.p_mean), std::pair(a.d.K_star, b.d.K_star)})
      worst = std::max(worst, relative(x, y));
    for (std::size_t c = 0; c < a.probe.size(); ++c) worst = std::max(worst, relative(a.probe[c], b.probe[c]));
    CHECK(a.d.n_free_surface == b.d.n_free_surface);
    // The mirror-antisymmetric sums cancel image by image: exactly 0 about lines through the origin.
    CHECK(a.d.centroid.norm() == 0.0);
    CHECK(a.d.momentum.norm() == 0.0);
    CHECK(a.d.angular_momentum == 0.0);
    CHECK(b.d.centroid.norm() < 1e-15);
  }
  CHECK(worst < 1e-10);  // measured: 4e-12 (eps_p)
  CHECK(q.history.back().d.KE > 0);
  // Lattice order: the quarter's particle (a, b) is the whole's (a + 8, b + 8), 16 per column.
  double dmax = 0;
  for (int i = 0; i < q.state.size(); ++i) {
    const int k = (i / 8 + 8) * 16 + i % 8 + 8;
    dmax = std::max({dmax, std::abs(q.state.x[i] - w.state.x[k]), std::abs(q.state.y[i] - w.state.y[k])});
  }
  CHECK(dmax < 1e-13);
}

TEST_CASE("quarter: the lattice laid is the whole lattice's quarter, jitter included", "[mirror]") {
  Scene whole = square_drop(false), quarter = square_drop(true), half = square_drop(false);
  for (Scene* s : {&whole, &quarter, &half}) s->drop.jitter = 0.2;
  half.symmetry.enabled = true;
  const ParticleState w = make_drop_lattice(whole), q = make_drop_lattice(quarter), h = make_drop_lattice(half);
  REQUIRE(w.size() == 256);
  REQUIRE(q.size() == 64);
  REQUIRE(h.size() == 128);
  for (int i = 0; i < q.size(); ++i) {
    const int k = (i / 8 + 8) * 16 + i % 8 + 8;
    CHECK(q.x[i] == w.x[k]);
    CHECK(q.y[i] == w.y[k]);
  }
  for (int i = 0; i < h.size(); ++i) {
    CHECK(h.x[i] == w.x[i + 128]);
    CHECK(h.y[i] == w.y[i + 128]);
  }
}

TEST_CASE("symmetry lines: the ellipse start is the whole ellipse's half and quarter", "[mirror]") {
  // The map is centred on the whole mirrored drop, so it keeps the lines where they are.
  Scene whole = square_drop(false), quarter = square_drop(true), half = square_drop(false);
  for (Scene* s : {&whole, &quarter, &half}) {
    s->initial.deform = "ellipse";
    s->initial.e = 0.6;
  }
  half.symmetry.enabled = true;
  const ParticleState w = make_initial_state(whole, Solids{}), q = make_initial_state(quarter, Solids{}),
                      h = make_initial_state(half, Solids{});
  REQUIRE(q.size() == 64);
  REQUIRE(h.size() == 128);
  for (int i = 0; i < q.size(); ++i) {
    const int k = (i / 8 + 8) * 16 + i % 8 + 8;
    CHECK(q.x[i] == Approx(w.x[k]).margin(1e-15));
    CHECK(q.y[i] == Approx(w.y[k]).margin(1e-15));
  }
  for (int i = 0; i < h.size(); ++i) {
    CHECK(h.x[i] == Approx(w.x[i + 128]).margin(1e-15));
    CHECK(h.y[i] == Approx(w.y[i + 128]).margin(1e-15));
  }
}

TEST_CASE("quarter: a particle that crosses the horizontal line carries on as its mirror partner", "[mirror]") {
  check_crossing(true);
}

TEST_CASE("quarter: fold_across_mirror reflects across each line crossed", "[mirror]") {
  ParticleState s = cloud_of({1.5, 0.5, 0.5, 1.5}, {2.5, 2.5, 1.5, 1.5}, 0.1);
  for (int i = 0; i < 4; ++i) {
    s.px[i] = 1.0 + i;
    s.py[i] = -2.0 - i;
  }
  fold_across_mirror(s, SymmetryLines{true, 1.0, true, 2.0});
  // Unmoved; across x; across both; across y.
  CHECK(s.x == std::vector<double>{1.5, 1.5, 1.5, 1.5});
  CHECK(s.y == std::vector<double>{2.5, 2.5, 2.5, 2.5});
  CHECK(s.px == std::vector<double>{1.0, -2.0, -3.0, 4.0});
  CHECK(s.py == std::vector<double>{-2.0, -3.0, 4.0, 5.0});
}

TEST_CASE("quarter: refusals name the file, the key and its value", "[mirror]") {
  const std::vector<std::string> q = {"symmetry.enabled=true", "symmetry.horizontal=true"};
  auto with = [&](std::vector<std::string> more) {
    more.insert(more.begin(), q.begin(), q.end());
    return scene_error(more);
  };
  CHECK(scene_error({"symmetry.horizontal=true"}) ==
        "quarter.toml: key 'symmetry.horizontal' = true: needs symmetry.enabled = true (the vertical line x = "
        "symmetry.x): the two lines model a quarter");
  CHECK_THAT(with({"gravity.g_y=-9.81"}), Catch::StartsWith("quarter.toml: key 'gravity.g_y' = -9.81: must be 0"));
  CHECK_THAT(with({"body.radius=0.1"}), Catch::StartsWith("quarter.toml: key 'body.radius' = 0.1: must be 0"));
  CHECK_THAT(with({"wall.0.point_y=-1"}),
             Catch::StartsWith("quarter.toml: key 'symmetry.horizontal' = true: cannot be combined with walls"));
  CHECK(with({}).empty());
  // An odd lattice has a column and a row on the lines: each particle there would be its own ghost.
  Scene odd = square_drop(true);
  odd.drop.L_over_dx = 15;
  odd.drop.centre_y = 0.5;  // the rows clear of y = 0, the middle column on x = 0
  CHECK_THROWS_WITH(make_drop_lattice(odd),
                    Catch::Contains("key 'drop.L_over_dx' = 15: a lattice column lies on the mirror line x = symmetry.x = "
                                    "0") && Catch::Contains("centre the drop on the line with an even drop.L_over_dx"));
  odd.drop.centre_x = 0.5;  // and the other way round
  odd.drop.centre_y = 0.0;
  CHECK_THROWS_WITH(make_drop_lattice(odd), Catch::Contains("a lattice row lies on the mirror line y = symmetry.y = 0"));
  // A cloud across the horizontal line: the geometry names symmetry.y.
  const ParticleState below = cloud_of({0.5, 0.6}, {0.5, -0.1}, 0.1);
  Geometry g;
  CHECK_THROWS_WITH(compute_geometry_with_ghosts(below, Solids{}, SymmetryLines{true, 0.0, true, 0.0}, g),
                    Catch::Contains("key 'symmetry.y' = 0: particle 1 at (0.6, -0.1) is not on the modelled side y > 0"));
}
