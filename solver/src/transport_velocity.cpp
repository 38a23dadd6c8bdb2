// Physics::transport_velocity: the velocity that carries the particle centres. Apart from
// physics.cpp, which assembles a stage's rates, because it is a term of its own (shifting + walls).
#include "fvpm/mirror.hpp"
#include "fvpm/parallel.hpp"
#include "fvpm/physics.hpp"
#include "fvpm/shifting.hpp"
#include "fvpm/walls.hpp"

namespace fvpm {
namespace {

// Particle i's transport velocity plus the wall-approach correction of each of its solid faces.
Vec2 wall_corrected(const ParticleState& s, const StageWork& w, const PhysicsConfig& cfg, int i) {
  const Geometry& G = w.geo;
  const Vec2 ui(w.xdot[i], w.ydot[i]);
  Vec2 x_dot = ui;
  const double layer = cfg.wall_layer > 0 ? cfg.wall_layer : 0.5 * s.R[i];
  for (int q = G.solid_face_offset[i]; q < G.solid_face_offset[i + 1]; ++q) {
    const SolidFace& face = G.solid_faces[q];
    x_dot += wall_approach_correction(ui, solid_velocity(w.solids, face.solid),
                                      solid_normal_at(w.solids, face.solid, face.foot), face.distance, layer,
                                      cfg.wall_floor);
  }
  return x_dot;
}

void correct_near_walls(const ParticleState& s, StageWork& w, const PhysicsConfig& cfg) {
  const int n = s.size();
#pragma omp parallel for schedule(static) if (n >= parallel_min_particles)
  for (int i = 0; i < n; ++i) {
    const Vec2 x_dot = wall_corrected(s, w, cfg, i);
    w.xdot[i] = x_dot.x();
    w.ydot[i] = x_dot.y();
  }
}

}  // namespace

// Transport velocity: u, plus the shifting velocity (shifting.hpp) if the scene enabled it, then
// the wall-approach correction (walls.hpp) of that velocity summed over the faces of i, so that
// shifting can never carry a centre into a solid faster than the fluid could.
void Physics::transport_velocity(const ParticleState& s, StageWork& w) const {
  w.xdot = w.prim.u;
  w.ydot = w.prim.v;
  if (cfg_.shifting())
    add_shifting_velocity({s.x, s.y, s.R, w.nbr, w.geo, w.solids}, cfg_.shift_speed, w.xdot, w.ydot);
  if (!w.solids.empty()) correct_near_walls(s, w, cfg_);
  if (cfg_.mirror.enabled) {
    copy_to_ghosts(w.xdot, w.n_real, w.ghost_src, -1.0);
    copy_to_ghosts(w.ydot, w.n_real, w.ghost_src);
  }
}

}  // namespace fvpm
