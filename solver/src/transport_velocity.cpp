// The velocity that carries the particle centres: shifting (shifting.cpp) and the wall-approach
// correction (walls.cpp) on top of u. Every term of the stage reads it.
#include "fvpm/mirror.hpp"
#include "fvpm/parallel.hpp"
#include "fvpm/shifting.hpp"
#include "fvpm/walls.hpp"

namespace fvpm {
namespace {

// Particle i's transport velocity plus the wall-approach correction of each of its solid faces.
Vec2 wall_corrected(const StageView& v, const TransportParams& prm, const std::vector<double>& xdot,
                    const std::vector<double>& ydot, int i) {
  const Geometry& G = v.geo;
  const Vec2 ui(xdot[i], ydot[i]);
  Vec2 x_dot = ui;
  const double layer = prm.wall_layer > 0 ? prm.wall_layer : 0.5 * v.s.R[i];
  for (int q = G.solid_face_offset[i]; q < G.solid_face_offset[i + 1]; ++q) {
    const SolidFace& face = G.solid_faces[q];
    x_dot += wall_approach_correction(ui, solid_velocity(v.solids, face.solid),
                                      solid_normal_at(v.solids, face.solid, face.foot), face.distance, layer,
                                      prm.wall_floor);
  }
  return x_dot;
}

void correct_near_walls(const StageView& v, const TransportParams& prm, std::vector<double>& xdot,
                        std::vector<double>& ydot) {
  const int n = v.size();
  parallel_for(n, [&](int i) {
    const Vec2 x_dot = wall_corrected(v, prm, xdot, ydot, i);
    xdot[i] = x_dot.x();
    ydot[i] = x_dot.y();
  });
}

}  // namespace

// The correction comes after shifting, so that shifting can never carry a centre into a solid
// faster than the fluid could.
void transport_velocity(const StageView& v, const TransportParams& prm, std::vector<double>& xdot,
                        std::vector<double>& ydot) {
  xdot = v.prim.u;
  ydot = v.prim.v;
  if (prm.shifting()) add_shifting_velocity({v.s.x, v.s.y, v.s.R, v.nbr, v.geo, v.solids}, prm.shift_speed, xdot, ydot);
  if (!v.solids.empty()) correct_near_walls(v, prm, xdot, ydot);
  copy_to_ghosts(xdot, v.n_real, v.ghosts, MirrorComponent::x);
  copy_to_ghosts(ydot, v.n_real, v.ghosts, MirrorComponent::y);
}

}  // namespace fvpm
