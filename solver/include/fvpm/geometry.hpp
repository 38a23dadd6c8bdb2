#pragma once
// Exact FVPM geometry for the top-hat kernel (docs/method.md section 3), all from one angular sweep
// per particle circle plus one sweep per solid surface:
//   gamma_ij, beta_ij = gamma_ij - gamma_ji, V_i, exposed area vector E_i, exposed arcs with their
//   end points (free-surface vertices and contact points), and the solid area vectors beta_ib.
// Kernel weights w_i = 1 (docs/method.md [A2]). Closure: sum_j beta_ij + sum_b beta_ib + E_i = 0.
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "fvpm/errors.hpp"
#include "fvpm/neighbours.hpp"
#include "fvpm/solids.hpp"
#include "fvpm/vec2.hpp"

namespace fvpm {

// Raised for configurations the geometry cannot represent (centre inside a solid, ...).
struct GeometryError : InputError {
  using InputError::InputError;
};

// End of an exposed arc: another particle's circle (a free-surface vertex), a solid surface
// (a contact point), or nothing (a fully exposed circle).
struct ArcEnd {
  static constexpr std::int32_t none = std::numeric_limits<std::int32_t>::min();
  std::int32_t who = none;  // >= 0: particle index; < 0 and != none: solid id -1 - who
  bool is_particle() const { return who >= 0; }
  bool is_solid() const { return who < 0 && who != none; }
  int solid() const { return -1 - who; }
};

// An exposed arc of particle i's support circle, CCW from angle theta_a to theta_b (radians,
// theta_b > theta_a, theta_b - theta_a <= 2 pi), measured at x_i.
struct ExposedArc {
  std::int32_t i;
  double theta_a, theta_b;
  ArcEnd start, end;
  Vec2 point_a, point_b;  // circle points at theta_a and theta_b
};

// Area vector between particle i and solid b: beta_ib = int psi_i n_b ds over the solid surface
// inside S_i (n_b = outward normal of the fluid).
struct SolidFace {
  std::int32_t i;
  std::int32_t solid;
  Vec2 beta;
  Vec2 foot;       // nearest point of the solid surface to x_i
  double distance;  // distance of x_i from the solid surface (> 0)
};

struct Geometry {
  // per particle
  std::vector<double> V;             // particle volume (area of psi_i), docs/method.md 3.5
  std::vector<Vec2> E;               // exposed-arc area vector (outward)
  std::vector<std::uint8_t> free_surface;  // 1 if the circle has an exposed arc
  // per neighbour slot (aligned with NeighbourList): for slot (i -> j)
  std::vector<Vec2> beta;            // beta_ij
  std::vector<Vec2> gamma_ij;        // gamma_ij
  std::vector<Vec2> gamma_ji;        // gamma_ji
  // sparse lists, ordered by particle index
  std::vector<ExposedArc> arcs;
  std::vector<SolidFace> solid_faces;
  std::vector<std::int32_t> solid_face_offset;  // size N+1: faces of i in [off[i], off[i+1])
  // Not a result: per slot (i -> j), the positions of the two events of S_j's arc in the sorted
  // event list of circle i's last sweep (255: none), a guess that makes the next sort linear.
  // Any content gives the same geometry; compute_geometry reads and rewrites it.
  std::vector<std::uint8_t> sweep_rank;
};

struct GeometryOptions {
  // Exposed arcs shorter than this angle [rad] are round-off slivers, not free surface.
  double min_arc_angle = 1e-12;
  // Reject a centre that is not strictly in the fluid (GeometryError). A caller that has made
  // the same check itself, with its own diagnosis, turns it off: one scan per stage.
  bool check_centres = true;
};

// Computes everything above. x, y, R: particle centres and support radii.
void compute_geometry(const std::vector<double>& x, const std::vector<double>& y,
                      const std::vector<double>& R, const Solids& solids,
                      const NeighbourList& nbr, Geometry& g, const GeometryOptions& opt = {});

}  // namespace fvpm
