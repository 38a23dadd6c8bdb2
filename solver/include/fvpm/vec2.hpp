#pragma once
// Small 2D vector type: Eigen's fixed-size vector, so least-squares and
// tensor code elsewhere can use Eigen directly.
#include <Eigen/Core>

namespace fvpm {

using Vec2 = Eigen::Vector2d;
using Mat2 = Eigen::Matrix2d;

// z-component of the 2D cross product a x b.
inline double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

// a rotated by -90 degrees: turns a chord P_b - P_a of a CCW arc into its outward normal integral.
inline Vec2 rot_cw(const Vec2& a) { return Vec2(a.y(), -a.x()); }

}  // namespace fvpm
