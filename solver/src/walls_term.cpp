// The solids' term of a stage: the wall faces' forces and volume terms, the discs' equations of
// motion, and the body time-step limit.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fvpm/parallel.hpp"
#include "fvpm/walls.hpp"

namespace fvpm {

// Each particle writes only its own rates.
void add_walls(const StageView& v, const AusmParams& ausm, const ViscousParams& viscous, WallWork& work, Rates& r) {
  const Primitives& P = v.prim;
  const Geometry& G = v.geo;
  const Solids& solids = v.solids;
  const std::vector<double>& R = v.s.R;
  const int n = v.size();
  work.face_force.assign(G.solid_faces.size(), Vec2(0, 0));
  parallel_for(n, [&](int i) {
    const int f0 = G.solid_face_offset[i], f1 = G.solid_face_offset[i + 1];
    if (f0 == f1) return;
    const Vec2 ui(P.u[i], P.v[i]);
    const FaceState Li{P.rho[i], ui, v.p_flux[i], P.c[i]};
    Vec2 f(0, 0);
    double dV = 0;
    for (int q = f0; q < f1; ++q) {
      const SolidFace& face = G.solid_faces[q];
      const double A = face.beta.norm();
      if (!(A > min_face_over_R * R[i])) continue;
      const Vec2 ub = solid_velocity(solids, face.solid);
      Vec2 fq = wall_pressure_force(Li, face.beta, ub, ausm);
      if (viscous.enabled() && !solid_slips(solids, face.solid)) {
        const double floor = viscous.wall_delta_min > 0 ? viscous.wall_delta_min : 0.25 * R[i];
        fq += wall_traction(ui, ub, face.beta / A, std::max(face.distance, floor), A, viscous.mu);
      }
      work.face_force[q] = fq;
      f += fq;
      dV += face.beta.dot(ub - Vec2(v.tx[i], v.ty[i]));
    }
    r.px[i] += f.x();
    r.py[i] += f.y();
    r.V[i] += dV;
  });
}

// The capillary part is F_c - F_i, what the contact particle does not keep (surface_tension.hpp);
// with gravity the hydrostatic pressure is p_h at the foot point. Serial sums in face order: the
// same result on any number of threads. Real particles only: with a symmetry line this is the
// force on the modelled half of the body.
void body_rates(const StageView& v, const GravityParams& gravity, const std::vector<ContactPoint>* contacts,
                WallWork& work, Rates& r) {
  const Solids& solids = v.solids;
  work.body_force.assign(solids.discs.size(), Vec2(0, 0));
  for (std::size_t q = 0; q < v.geo.solid_faces.size(); ++q) {
    const SolidFace& face = v.geo.solid_faces[q];
    const int k = solids.disc_index(face.solid);
    if (k < 0 || face.i >= v.n_real) continue;
    Vec2 F = -work.face_force[q];
    if (gravity.enabled()) F += gravity.hydro.pressure(face.foot) * face.beta;
    work.body_force[k] += F;
  }
  if (contacts)
    for (const ContactPoint& c : *contacts) {
      const int k = solids.disc_index(c.solid);
      if (k >= 0 && c.i < v.n_real) work.body_force[k] += c.F_c - c.F;
    }
  for (std::size_t k = 0; k < solids.discs.size(); ++k) {
    const Disc& d = solids.discs[k];
    r.body[4 * k] = d.velocity.x();
    r.body[4 * k + 1] = d.velocity.y();
    if (!d.dynamic()) continue;
    const Vec2 a = gravity.g + work.body_force[k] / d.mass;
    r.body[4 * k + 2] = d.vertical_only ? 0.0 : a.x();
    r.body[4 * k + 3] = a.y();
  }
}

double max_body_speed(const std::vector<double>& body) {
  double speed = 0.0;
  for (std::size_t k = 0; k + 3 < body.size(); k += 4) speed = std::max(speed, std::hypot(body[k + 2], body[k + 3]));
  return speed;
}

double dt_body(double dx, double cfl, double body_speed) {
  if (!(body_speed > 0.0)) return std::numeric_limits<double>::infinity();
  return cfl * dx / body_speed;
}

}  // namespace fvpm
