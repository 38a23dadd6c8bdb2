#include "fvpm/setup.hpp"

#include "fvpm/cloud_io.hpp"
#include "fvpm/input_file.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace fvpm {

long max_particles() {
  const double memory = static_cast<double>(physical_memory_bytes());
  return memory > 0 ? static_cast<long>(std::min(memory / bytes_per_particle, 2e9)) : 2000000000L;
}

void check_fits_in_memory(const Scene& scene, double particles, const std::string& key_value) {
  if (particles <= static_cast<double>(max_particles())) return;
  throw SceneError(fmt::format("{}: {}: {:.3g} particles need ~{:.3g} GB (~{:.0f} KB each), more than this "
                               "machine's {:.3g} GB",
                               scene.source, key_value, particles, particles * bytes_per_particle * 1e-9,
                               bytes_per_particle / 1024, static_cast<double>(physical_memory_bytes()) * 1e-9));
}

double lattice_spacing(const Scene& scene) { return scene.drop.L / scene.drop.L_over_dx; }

int lattice_rows(const Scene& scene) {
  if (scene.drop.shape != "rectangle") return scene.drop.L_over_dx;
  const double h = scene.drop.height > 0 ? scene.drop.height : scene.drop.L;
  return static_cast<int>(std::lround(h / lattice_spacing(scene)));
}

void apply_hydrostatic_density(ParticleState& s, const Geometry& geo, const Hydrostatic& h) {
  for (int i = 0; i < s.size(); ++i) {
    s.m[i] = h.density(Vec2(s.x[i], s.y[i])) * geo.V[i];
    s.px[i] = 0.0;
    s.py[i] = 0.0;
  }
}

namespace {

// Graded lattice (scene.drop.coarsen_*): the coarsening level of cell (a, b) of an n x n_up lattice
// laid along the wall tangent: the largest k whose aligned 2^k x 2^k block fits in the lattice and
// whose near edge lies beyond coarsen_beyond 2^(k-1) from the body's axis, at t_axis along the
// tangent from the base centre. Blocks nest, so each cell belongs to exactly one particle.
int coarsen_level(const Scene::Drop& d, int a, int b, int n, int n_up, double dx, double t_axis) {
  for (int k = d.coarsen_levels; k > 0; --k) {
    const int B = 1 << k, a0 = a - a % B, b0 = b - b % B;
    if (a0 + B > n || b0 + B > n_up) continue;
    const double lo = (a0 - 0.5 * n) * dx - t_axis, hi = (a0 + B - 0.5 * n) * dx - t_axis;
    const double near = lo > 0 ? lo : (hi < 0 ? -hi : 0.0);
    if (near > d.coarsen_beyond * (B / 2)) return k;
  }
  return 0;
}

// What both lattices need: the spacing, the body to leave out and the jitter's random numbers.
struct LatticeContext {
  const Scene& scene;
  double dx, L;
  int n, n_up;
  bool circle;
  Vec2 body_c;
  double body_r;  // lattice points closer than this to the body centre are left out; -1 = no body
  std::mt19937_64 rng;
  long cap = max_particles();
  SymmetryLines lines;

  explicit LatticeContext(const Scene& sc)
      : scene(sc), dx(lattice_spacing(sc)), L(sc.drop.L), n(sc.drop.L_over_dx),
        n_up(sc.drop.shape == "rectangle" ? lattice_rows(sc) : n), circle(sc.drop.shape == "circle"),
        body_c(sc.body.centre_x, sc.body.centre_y),
        // Lattice points within dx/2 of the body are left out, as next to a wall.
        body_r(sc.body.radius > 0 ? sc.body.radius + 0.5 * dx : -1.0), rng(sc.drop.seed), lines(symmetry_lines(sc)) {}
  bool in_body(const Vec2& p) const { return (p - body_c).norm() < body_r; }
  // Explicit uniform in [-1, 1): std distributions are implementation-defined.
  double uniform() { return 2.0 * static_cast<double>(rng() >> 11) * 0x1.0p-53 - 1.0; }
  // Every particle laid goes through here: a lattice larger than memory is refused while it is
  // still 24 bytes a particle.
  void add(ParticleState& s, std::vector<double>& R, const Vec2& p, double radius) {
    if (static_cast<long>(s.x.size()) >= cap) {
      const bool tall = scene.drop.shape == "rectangle" && n_up > n;
      check_fits_in_memory(scene, static_cast<double>(n) * n_up,
                           tall ? fmt::format("key 'drop.height' = {}", scene.drop.height)
                                : fmt::format("key 'drop.L_over_dx' = {}", scene.drop.L_over_dx));
    }
    s.x.push_back(p.x());
    s.y.push_back(p.y());
    R.push_back(radius);
  }
};

// A lattice point on a mirror line: refused, naming the key that puts a column (row) there.
[[noreturn]] void refuse_on_line(const Scene& scene, char line, double at) {
  const bool by_height = line == 'y' && scene.drop.shape == "rectangle" && scene.drop.height > 0;
  const std::string key = by_height ? fmt::format("key 'drop.height' = {}", scene.drop.height)
                                    : fmt::format("key 'drop.L_over_dx' = {}", scene.drop.L_over_dx);
  throw SceneError(fmt::format("{}: {}: a lattice {} lies on the mirror line {} = symmetry.{} = {}, where a particle "
                               "would coincide with its own ghost: centre the drop on the line with an even {}",
                               scene.source, key, line == 'x' ? "column" : "row", line, line, at,
                               by_height ? "number of rows (drop.height / dx)" : "drop.L_over_dx"));
}

// Whether the lattice point q (before its jitter) is in the modelled part of the scene.
bool in_modelled_part(const LatticeContext& c, const Vec2& q) {
  const SymmetryLines& m = c.lines;
  if (!m.enabled) return true;
  if (std::abs(q.x() - m.x) < 0.25 * c.dx) refuse_on_line(c.scene, 'x', m.x);
  if (m.horizontal && std::abs(q.y() - m.y) < 0.25 * c.dx) refuse_on_line(c.scene, 'y', m.y);
  return m.crossed(q.x(), q.y()) == 0;
}

// Drop resting on a wall, laid in the wall frame: normal N into the fluid, tangent T = (N_y, -N_x)
// (T = +x for a floor). Offsets from the base centre are (a + 1/2 - n/2) dx along T, exact
// mirror images of each other, and (b + 1/2) dx along N, so a lattice centred at x = 0 on a
// floor is bit-for-bit symmetric about x = 0.
void lay_on_wall(LatticeContext& c, ParticleState& s, std::vector<double>& R) {
  const Scene& scene = c.scene;
  if (scene.drop.on_wall >= static_cast<int>(scene.walls.size()))
    throw SceneError(fmt::format("{}: key 'drop.on_wall' = {}: names no [[wall]]", scene.source, scene.drop.on_wall));
  const auto& w = scene.walls[scene.drop.on_wall];
  const Vec2 N = Vec2(w.normal_x, w.normal_y).normalized(), T(N.y(), -N.x()), P0(w.point_x, w.point_y);
  const Vec2 centre(scene.drop.centre_x, scene.drop.centre_y);
  const Vec2 base = centre - (centre - P0).dot(N) * N;  // foot of the centre on the wall
  const double dx = c.dx, L = c.L, t_axis = (c.body_c - base).dot(T), rho = scene.kernel.R_over_dx;
  for (int a = 0; a < c.n; ++a)
    for (int b = 0; b < c.n_up; ++b) {
      const int B = 1 << coarsen_level(scene.drop, a, b, c.n, c.n_up, dx, t_axis);
      if (a % B != 0 || b % B != 0) continue;  // one particle per block, laid at its first cell
      // A block's particle sits mid-block along the wall, and so high that its support tops out
      // where the finest particles' do: a flat free surface across the levels.
      double t = (a + 0.5 * B - 0.5 * c.n) * dx, h = (b + 0.5 + (B - 1) * (1.0 - rho)) * dx;
      if (c.circle && t * t + (h - 0.5 * L) * (h - 0.5 * L) > 0.25 * L * L) continue;
      const Vec2 q = base + t * T + h * N;
      if (scene.drop.jitter > 0) {  // jitter <= 0.45 dx keeps every centre above the wall
        t += scene.drop.jitter * dx * c.uniform();
        h += scene.drop.jitter * dx * c.uniform();
      }
      if (!in_modelled_part(c, q)) continue;  // a drop across a mirror line: its modelled part
      const Vec2 p = base + t * T + h * N;
      if (B == 1 ? c.in_body(p) : (p - c.body_c).norm() < scene.body.radius + 0.5 * B * dx) continue;
      c.add(s, R, p, rho * B * dx);
    }
}

// A free drop (or bath) centred on drop.centre; with symmetry lines its modelled part.
void lay_free(LatticeContext& c, ParticleState& s, std::vector<double>& R) {
  const Scene& scene = c.scene;
  const double dx = c.dx, L = c.L;
  const Vec2 centre(scene.drop.centre_x, scene.drop.centre_y);
  for (int a = 0; a < c.n; ++a)
    for (int b = 0; b < c.n_up; ++b) {
      double px = (a + 0.5) * dx - 0.5 * L, py = (b + 0.5) * dx - 0.5 * c.n_up * dx;
      if (c.circle && px * px + py * py > 0.25 * L * L) continue;
      const Vec2 q = Vec2(px, py) + centre;
      if (scene.drop.jitter > 0) {  // drawn for every point, so a kept one has the whole lattice's
        px += scene.drop.jitter * dx * c.uniform();
        py += scene.drop.jitter * dx * c.uniform();
      }
      if (!in_modelled_part(c, q)) continue;
      const Vec2 p(px + scene.drop.centre_x, py + scene.drop.centre_y);
      if (c.in_body(p)) continue;
      c.add(s, R, p, scene.kernel.R_over_dx * dx);
    }
}

}  // namespace

ParticleState make_drop_lattice(const Scene& scene) {
  if (scene.drop.shape != "circle" && scene.drop.shape != "rectangle" && scene.drop.shape != "square")
    throw SceneError(fmt::format("{}: key 'drop.shape' = '{}': not square, circle or rectangle", scene.source,
                                 scene.drop.shape));
  LatticeContext c(scene);
  ParticleState s;
  std::vector<double> R;  // support radii: uniform, or by level on a graded lattice
  if (scene.drop.on_wall >= 0) lay_on_wall(c, s, R);
  else lay_free(c, s, R);
  const int N = static_cast<int>(s.x.size());
  s.R = std::move(R);
  s.m.assign(N, 0.0);
  s.px.assign(N, 0.0);
  s.py.assign(N, 0.0);
  s.V_evolved.assign(N, 0.0);
  return s;
}

void initialise_at_rest(ParticleState& s, const Solids& solids, double rho0, const SymmetryLines& lines) {
  Geometry geo;
  compute_geometry_with_ghosts(s, solids, lines, geo);
  for (int i = 0; i < s.size(); ++i) {
    s.m[i] = rho0 * geo.V[i];
    s.V_evolved[i] = geo.V[i];
    s.px[i] = 0.0;
    s.py[i] = 0.0;
  }
}

}  // namespace fvpm

namespace fvpm {

void apply_ellipse_map(ParticleState& s, double e, double cx, double cy) {
  const double phi = e * std::numbers::pi, k = std::sqrt(2.0 / std::sin(phi));
  const double ax = k * std::sin(0.5 * phi), ay = k * std::cos(0.5 * phi);
  for (int i = 0; i < s.size(); ++i) {
    s.x[i] = cx + ax * (s.x[i] - cx);
    s.y[i] = cy + ay * (s.y[i] - cy);
  }
}

namespace {

std::string solid_name(const Solids& solids, int b) {
  return solids.wall_at(b) ? fmt::format("wall.{}", b) : std::string("the body");
}

// A start the geometry cannot represent is an input error, named by the scene file and the key
// that produced it: no particles at all, or a centre inside a wall or the body. Checked
// before the first geometry sweep, which would only say "inside solid b".
void check_initial_state(const Scene& scene, const ParticleState& s, const Solids& solids) {
  if (s.size() == 0 && scene.symmetry.enabled)  // a lattice only, laid on the modelled side (lay_free)
    throw SceneError(fmt::format("{}: key 'drop.centre' = ({}, {}): no lattice point lies on the modelled side of the "
                                 "symmetry line(s): the fluid is empty", scene.source, scene.drop.centre_x,
                                 scene.drop.centre_y));
  if (s.size() == 0)  // a lattice only: a cloud file without particles is refused by its reader
    throw SceneError(fmt::format("{}: key 'body.radius' = {}: the body covers every lattice point of the drop: "
                                 "the fluid is empty", scene.source, scene.body.radius));
  const std::string key = scene.initial.from.empty()
                              ? fmt::format("key 'drop.centre' = ({}, {})", scene.drop.centre_x, scene.drop.centre_y)
                              : fmt::format("key 'initial.from' = '{}'", scene.initial.from);
  // Two particles at one centre have no face between them: the geometry of the pair is undefined.
  std::vector<int> order(static_cast<std::size_t>(s.size()));
  for (int i = 0; i < s.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](int a, int b) { return std::pair(s.x[a], s.y[a]) < std::pair(s.x[b], s.y[b]); });
  for (std::size_t k = 1; k < order.size(); ++k) {
    const int a = std::min(order[k - 1], order[k]), b = std::max(order[k - 1], order[k]);
    if (s.x[a] == s.x[b] && s.y[a] == s.y[b])
      throw SceneError(fmt::format("{}: {}: particles {} and {} have the same centre ({}, {})", scene.source, key, a, b,
                                   s.x[a], s.y[a]));
  }
  for (int b = 0; b < solids.count(); ++b)
    for (int i = 0; i < s.size(); ++i)
      if (!(fluid_distance(solids, b, Vec2(s.x[i], s.y[i])) > 0.0))
        throw SceneError(fmt::format("{}: {}: particle {} at ({}, {}) starts inside {}", scene.source, key, i, s.x[i],
                                     s.y[i], solid_name(solids, b)));
}

// The mass centroid of the whole mirrored scene: the particles and all their images (on a
// vertical line too, whose diagnostics report the half: the ellipse map must keep the line).
Vec2 whole_centroid(const ParticleState& s, const SymmetryLines& lines) {
  double M = 0, mx = 0, my = 0;
  std::vector<Reflection> whole = lines.images();
  whole.insert(whole.begin(), 0);
  for (Reflection r : whole)
    for (int i = 0; i < s.size(); ++i) {
      M += s.m[i];
      mx += s.m[i] * lines.reflect_x(r, s.x[i]);
      my += s.m[i] * lines.reflect_y(r, s.y[i]);
    }
  return Vec2(mx / M, my / M);
}

// The initial.from cloud; its errors name the scene and the key as well as the CSV file and line.
CsvColumns load_initial_columns(const Scene& scene) {
  const std::string key = fmt::format("{}: key 'initial.from' = '{}'", scene.source, scene.initial.from);
  try {
    return load_csv_columns(scene.initial.from, {"x", "y", "u", "v", "m", "R"});
  } catch (const IoError& e) {
    throw IoError(fmt::format("{}: {}", key, e.what()));
  } catch (const InputError& e) {
    throw SceneError(fmt::format("{}: {}", key, e.what()));
  }
}

}  // namespace

SymmetryLines symmetry_lines(const Scene& scene) {
  const Scene::Symmetry& m = scene.symmetry;
  return {m.enabled, m.x, m.horizontal, m.y};
}

ParticleState make_initial_state(const Scene& scene, const Solids& solids) {
  ParticleState s;
  if (scene.initial.from.empty()) {
    s = make_drop_lattice(scene);
    check_initial_state(scene, s, solids);  // before initialise_at_rest sweeps the geometry
    initialise_at_rest(s, solids, scene.fluid.rho0, symmetry_lines(scene));
  } else {
    CsvColumns c = load_initial_columns(scene);
    check_fits_in_memory(scene, static_cast<double>(c[0].size()), fmt::format("key 'initial.from' = '{}'", scene.initial.from));
    const int n = static_cast<int>(c[0].size());
    s.x = c[0];
    s.y = c[1];
    s.m = c[4];
    s.R = c[5];
    s.px.resize(n);
    s.py.resize(n);
    for (int i = 0; i < n; ++i) {
      if (!(s.m[i] > 0.0))
        throw SceneError(fmt::format("{}: key 'initial.from' = '{}': particle {}: m = {}: must be > 0", scene.source,
                                     scene.initial.from, i, s.m[i]));
      s.px[i] = scene.initial.zero_velocity ? 0.0 : s.m[i] * c[2][i];
      s.py[i] = scene.initial.zero_velocity ? 0.0 : s.m[i] * c[3][i];
    }
  }
  if (scene.initial.deform == "ellipse") {
    const Vec2 c = whole_centroid(s, symmetry_lines(scene));
    apply_ellipse_map(s, scene.initial.e, c.x(), c.y());
  }
  check_initial_state(scene, s, solids);  // a cloud file, or a lattice the ellipse map moved
  Geometry geo;  // the evolved-volume diagnostic starts from the geometric volume
  compute_geometry_with_ghosts(s, solids, symmetry_lines(scene), geo);
  s.V_evolved.assign(geo.V.begin(), geo.V.begin() + s.size());
  return s;
}

Solids scene_solids(const Scene& scene) {
  Solids s;
  for (const auto& w : scene.walls) {
    Wall wall;
    wall.point = Vec2(w.point_x, w.point_y);
    wall.normal = Vec2(w.normal_x, w.normal_y).normalized();
    wall.theta_e = w.theta_e;
    wall.kind = w.kind == "free_slip" ? WallKind::free_slip : WallKind::no_slip;
    s.walls.push_back(wall);
  }
  if (scene.body.radius > 0) {
    Disc d;
    d.centre = Vec2(scene.body.centre_x, scene.body.centre_y);
    d.radius = scene.body.radius;
    d.theta_e = scene.body.theta_e;
    d.velocity = Vec2(scene.body.velocity_x, scene.body.velocity_y);
    // On a symmetry line only the half on the modelled side is modelled, and it feels only the
    // real particles' forces (walls.hpp body_rates): its mass is the half's.
    d.mass = scene.body.density * std::numbers::pi * d.radius * d.radius * (scene.symmetry.enabled ? 0.5 : 1.0);
    d.vertical_only = scene.body.motion == "vertical";
    s.discs.push_back(d);
  }
  return s;
}

// Each term's parameters from its own scene section (and the lattice spacing where a length
// scales with it).
PhysicsConfig physics_config(const Scene& scene) {
  const double dx = lattice_spacing(scene);
  PhysicsConfig c;
  c.eos = TaitEOS{scene.fluid.rho0, scene.fluid.c0, scene.fluid.gamma};
  c.cfl = scene.run.cfl;
  c.mirror = symmetry_lines(scene);
  c.ausm = AusmParams{scene.ausm.M_inf, scene.ausm.K_p, scene.ausm.K_u, scene.ausm.sigma_p};
  c.viscous = ViscousParams{scene.fluid.mu, 0.25 * dx};  // docs/method.md 4.1
  c.surface_tension = SurfaceTensionParams{scene.fluid.sigma};
  c.gravity.g = Vec2(scene.gravity.g_x, scene.gravity.g_y);  // its hydrostatic state: simulation.cpp
  c.transport.shift_speed = scene.transport.shift_speed;
  c.transport.wall_layer = 0.5 * dx;                               // walls.hpp wall_approach_correction
  if (c.transport.shifting()) c.transport.wall_floor = 0.25 * dx;  // walls.hpp wall_approach_correction
  return c;
}

}  // namespace fvpm
