#pragma once
// [probe.contact_angle]: the contact angle of the drop resting on wall drop.on_wall through the
// liquid (contact_angle.hpp, docs/method.md 9.3), as history columns theta, theta_hb, theta_area,
// theta_d (NaN in a row where the measurement fails), the cap's base_width, base_mid, cap_height,
// the fit's R_c and fit_rms, and min_wall_distance; the last measurement whole in summary.json.
// With a vertical mirror line the angle, base and area are the whole drop's (contact_angle.hpp).
#include "fvpm/contact_angle.hpp"
#include "fvpm/probe.hpp"

namespace fvpm {

class ContactAngleProbe : public Probe {
 public:
  explicit ContactAngleProbe(const Scene& scene);
  std::string name() const override { return "contact_angle"; }
  std::vector<ProbeColumn> columns() const override;
  std::vector<std::string> notes() const override;
  void observe(const ProbeView& v, const Diagnostics& d, std::vector<double>& values) override;
  void summarise(nlohmann::json& summary, const HistoryRow&, std::span<const double>) const override;
  const ContactAngle& last() const { return last_; }  // at the last history row

 private:
  int wall_;
  double theta_e_, exclusion_;  // [deg]; [m]
  SymmetryLines mirror_;        // a vertical line alone: the whole drop is measured
  ContactAngle last_;
};

// The contact angle at the last history row of a run with [probe.contact_angle].
const ContactAngle& final_contact_angle(const RunResult& r);

}  // namespace fvpm
