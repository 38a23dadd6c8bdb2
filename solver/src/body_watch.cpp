#include "fvpm/body_watch.hpp"

#include <algorithm>

#include <fmt/format.h>

namespace fvpm {

const char* to_string(Outcome o) {
  switch (o) {
    case Outcome::open: return "open";
    case Outcome::floats: return "floats";
    case Outcome::sinks: return "sinks";
  }
  return "?";
}

BodyWatch::BodyWatch(const Vec2& g, double datum, double radius, double sink_depth, double max_depth)
    : g_hat_(g.normalized()), datum_(datum), radius_(radius), sink_depth_(sink_depth), max_depth_(max_depth) {}

Outcome BodyWatch::observe(const BodySample& s) {
  if (outcome_ != Outcome::open) return outcome_;
  const double d = depth(s.centre);  // > 0: below the datum
  max_depth_ = std::max(max_depth_, d);
  const double top = d - radius_;
  if (top > sink_depth_) decide(s, Outcome::sinks, fmt::format("top passed the sink depth {:.6g} m", sink_depth_));
  else if (top > 0.0 && s.contacts == 0) decide(s, Outcome::sinks, "menisci closed over the body");
  else if (max_depth_ - d > 0.1 * radius_ && s.contacts > 0)
    decide(s, Outcome::floats, "rose 0.1 r above its deepest point with menisci attached");
  return outcome_;
}

Outcome BodyWatch::finish(const BodySample& s) {
  if (outcome_ == Outcome::open && s.contacts > 0) decide(s, Outcome::floats, "held by its menisci at the end of the run");
  return outcome_;
}

void BodyWatch::decide(const BodySample& s, Outcome o, const std::string& why) {
  const double d = depth(s.centre);
  outcome_ = o;
  t_decided_ = s.t;
  evidence_ = fmt::format("{} at t = {:.6g} s: centre depth {:.6g} m (deepest {:.6g} m), top depth {:.6g} m, "
                          "velocity along g {:.6g} m/s, {} contact points",
                          why, s.t, d, max_depth_, d - radius_, g_hat_.dot(s.velocity), s.contacts);
}

}  // namespace fvpm
