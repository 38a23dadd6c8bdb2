#include "fvpm/probe_contact_angle.hpp"

#include <limits>

#include "fvpm/setup.hpp"

namespace fvpm {

ContactAngleProbe::ContactAngleProbe(const Scene& scene)
    : wall_(scene.drop.on_wall),
      theta_e_(scene.walls.at(scene.drop.on_wall).theta_e),
      exclusion_(scene.probe.contact_angle.exclusion * lattice_spacing(scene)),
      mirror_(symmetry_lines(scene)) {}

std::vector<ProbeColumn> ContactAngleProbe::columns() const {
  return chained_columns("wall_time", {"theta", "theta_hb", "theta_area", "theta_d", "base_width", "base_mid",
                                       "cap_height", "R_c", "fit_rms", "min_wall_distance"});
}

std::vector<std::string> ContactAngleProbe::notes() const {
  return {"contact angle through the liquid [deg] (docs/method.md 9.3): theta circle fit, theta_hb = 2 atan(2h/b), "
          "theta_area from sum V_i = R_c^2 (theta - sin theta cos theta), theta_d paper Fig. 3 at the contact "
          "points; base_width, base_mid (along the wall tangent), cap_height, R_c, fit_rms, min_wall_distance [m]"};
}

void ContactAngleProbe::observe(const ProbeView& v, const Diagnostics& d, std::vector<double>& values) {
  last_ = measure_contact_angle(v.s.x, v.s.y, v.s.R, v.w.geo.V, v.w.geo, v.w.solids, wall_, v.w.surface_tension.contacts,
                                exclusion_, mirror_);
  const ContactAngle& c = last_;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double x : {c.theta, c.theta_hb, c.theta_area, c.theta_d, c.base, c.base_mid, c.height, c.R_c, c.fit_rms})
    values.push_back(c.ok ? x : nan);
  values.push_back(d.min_wall_distance);
}

void ContactAngleProbe::summarise(nlohmann::json& summary, const HistoryRow&, std::span<const double>) const {
  const ContactAngle& c = last_;
  if (!c.ok) return;
  summary["final"]["contact_angle"] = {
      {"wall", wall_},          {"theta_e", theta_e_},       {"theta", c.theta},     {"theta_hb", c.theta_hb},
      {"theta_area", c.theta_area}, {"theta_d", c.theta_d},  {"R_c", c.R_c},         {"y_c", c.y_c},
      {"fit_rms", c.fit_rms},   {"fit_points", c.fit_points}, {"base_width", c.base}, {"base_mid", c.base_mid},
      {"cap_height", c.height}, {"contact_points", c.contact_points}};
}

const ContactAngle& final_contact_angle(const RunResult& r) {
  return require_probe<ContactAngleProbe>(r, "[probe.contact_angle]").last();
}

}  // namespace fvpm
