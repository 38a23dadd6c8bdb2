#pragma once
// Float/sink classification of a body released onto a liquid surface (the cylinder impact of
// docs/method.md 10). The criterion is physical and stated here so a result can be checked:
//   sinks   the body's top passes `sink_depth` below the undisturbed surface (the datum), or the
//           body is under the datum with no exposed arc left on it: the menisci have closed over
//           it. Choose sink_depth beyond the deepest meniscus a fixed contact angle allows,
//           2 l_c sin(theta/2) <= 2 l_c (docs/method.md 10.4): from there no quasi-static state holds it.
//   floats  the body has risen 10% of its radius above its deepest point with menisci still
//           attached: the capillary and pressure forces arrested and reversed it (the margin keeps
//           an acoustic rebound at impact from counting), or, at the end of the run (finish()),
//           it is still held with menisci attached above the sink depth.
//   open    neither.
#include <string>
#include <vector>

#include "fvpm/geometry.hpp"
#include "fvpm/vec2.hpp"

namespace fvpm {

enum class Outcome { open, floats, sinks };
const char* to_string(Outcome o);

// One observation of the body: centre, velocity and the number of exposed-arc ends on it.
struct BodySample {
  double t = 0;
  Vec2 centre{0, 0}, velocity{0, 0};
  int contacts = 0;
};

class BodyWatch {
 public:
  // g: gravity; datum: g_hat . x at the undisturbed surface; radius, sink_depth [m].
  // max_depth: deepest centre depth seen before (a restarted run continues the watch).
  BodyWatch(const Vec2& g, double datum, double radius, double sink_depth, double max_depth = -1e300);
  // Feeds one sample; returns the outcome once decided (it does not change afterwards).
  Outcome observe(const BodySample& s);
  // End of the run: a body still held by its menisci floats.
  Outcome finish(const BodySample& s);
  Outcome outcome() const { return outcome_; }
  double t_decided() const { return t_decided_; }
  double max_depth() const { return max_depth_; }  // deepest centre depth below the datum [m]
  double depth(const Vec2& centre) const { return g_hat_.dot(centre) - datum_; }
  const std::string& evidence() const { return evidence_; }

 private:
  void decide(const BodySample& s, Outcome o, const std::string& why);
  Vec2 g_hat_;
  double datum_, radius_, sink_depth_;
  double max_depth_ = -1e300, t_decided_ = -1;
  Outcome outcome_ = Outcome::open;
  std::string evidence_;
};

}  // namespace fvpm
