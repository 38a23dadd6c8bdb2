#include "harness/clouds.hpp"

#include <cmath>
#include <stdexcept>

namespace fvpm::verify {

bool Region::contains(double x, double y) const {
  const double dx = x - centre.x(), dy = y - centre.y();
  switch (kind) {
    case Kind::disc: return dx * dx + dy * dy <= outer * outer;
    case Kind::square: return std::abs(dx) <= outer && std::abs(dy) <= outer;
    case Kind::annulus: {
      const double r2 = dx * dx + dy * dy;
      return r2 <= outer * outer && r2 >= inner * inner;
    }
  }
  return false;
}

double Region::area() const {
  const double pi = 3.141592653589793;
  switch (kind) {
    case Kind::disc: return pi * outer * outer;
    case Kind::square: return 4.0 * outer * outer;
    case Kind::annulus: return pi * (outer * outer - inner * inner);
  }
  return 0.0;
}

Cloud lattice_cloud(Lattice lattice, double dx, const Region& region, double R_over_dx) {
  if (!(dx > 0.0) || !(R_over_dx > 0.0)) throw std::invalid_argument("lattice_cloud: dx and R must be > 0");
  Cloud c;
  const double h = 0.5 * std::sqrt(3.0);  // row height of the hexagonal lattice / dx
  const int nj = static_cast<int>(region.outer / (lattice == Lattice::square ? dx : h * dx)) + 2;
  for (int j = -nj; j <= nj; ++j) {
    // Hexagonal rows shift by j/2; widen the i range so every row still spans the region.
    const int shift = lattice == Lattice::square ? 0 : (j >= 0 ? j / 2 : (j - 1) / 2);
    const int ni = static_cast<int>(region.outer / dx) + 2;
    for (int i = -ni - shift; i <= ni - shift; ++i) {
      double px, py;
      if (lattice == Lattice::square) {
        px = region.centre.x() + i * dx;
        py = region.centre.y() + j * dx;
      } else {
        px = region.centre.x() + (i + 0.5 * j) * dx;
        py = region.centre.y() + (h * j) * dx;
      }
      if (!region.contains(px, py)) continue;
      c.x.push_back(px);
      c.y.push_back(py);
      c.R.push_back(R_over_dx * dx);
      c.li.push_back(i);
      c.lj.push_back(j);
    }
  }
  return c;
}

void jitter(Cloud& c, double dx, double fraction, std::uint64_t seed) {
  Rng rng(seed);
  for (int k = 0; k < c.size(); ++k) {
    const Vec2 u = rng.in_unit_disc();
    c.x[k] += fraction * dx * u.x();
    c.y[k] += fraction * dx * u.y();
  }
}

void vary_radii(Cloud& c, double fraction, std::uint64_t seed) {
  Rng rng(seed);
  for (double& r : c.R) r *= 1.0 + fraction * (2.0 * rng.uniform() - 1.0);
}

Cloud random_cloud(int n, const Region& region, double dx, double R_over_dx, double R_variation,
                   std::uint64_t seed) {
  Rng rng(seed);
  Cloud c;
  const double L = region.outer;
  while (c.size() < n) {
    const double px = region.centre.x() + L * (2.0 * rng.uniform() - 1.0);
    const double py = region.centre.y() + L * (2.0 * rng.uniform() - 1.0);
    if (!region.contains(px, py)) continue;
    c.x.push_back(px);
    c.y.push_back(py);
    c.R.push_back(R_over_dx * dx * (1.0 + R_variation * (2.0 * rng.uniform() - 1.0)));
  }
  return c;
}

void remove_inside(Cloud& c, const Solids& solids, double margin) {
  Cloud out;
  for (int k = 0; k < c.size(); ++k) {
    bool keep = true;
    for (const Wall& w : solids.walls) {
      const double s = (c.x[k] - w.point.x()) * w.normal.x() + (c.y[k] - w.point.y()) * w.normal.y();
      if (!(s > margin)) keep = false;
    }
    for (const Disc& d : solids.discs) {
      const double ex = c.x[k] - d.centre.x(), ey = c.y[k] - d.centre.y();
      if (!(std::sqrt(ex * ex + ey * ey) - d.radius > margin)) keep = false;
    }
    if (!keep) continue;
    out.x.push_back(c.x[k]);
    out.y.push_back(c.y[k]);
    out.R.push_back(c.R[k]);
    if (c.has_lattice()) {
      out.li.push_back(c.li[k]);
      out.lj.push_back(c.lj[k]);
    }
  }
  c = std::move(out);
}

namespace {
Vec2 rotate(const Vec2& v, double cs, double sn) { return Vec2(cs * v.x() - sn * v.y(), sn * v.x() + cs * v.y()); }
}  // namespace

Cloud moved(const Cloud& c, double angle, const Vec2& shift) {
  const double cs = std::cos(angle), sn = std::sin(angle);
  Cloud out = c;
  for (int k = 0; k < c.size(); ++k) {
    const Vec2 p = rotate(Vec2(c.x[k], c.y[k]), cs, sn) + shift;
    out.x[k] = p.x();
    out.y[k] = p.y();
  }
  return out;
}

Solids moved(const Solids& s, double angle, const Vec2& shift) {
  const double cs = std::cos(angle), sn = std::sin(angle);
  Solids out = s;
  for (Wall& w : out.walls) {
    w.point = rotate(w.point, cs, sn) + shift;
    w.normal = rotate(w.normal, cs, sn);
  }
  for (Disc& d : out.discs) d.centre = rotate(d.centre, cs, sn) + shift;
  return out;
}

}  // namespace fvpm::verify
