#include "harness/metrics.hpp"

#include <cmath>
#include <stdexcept>

#include <gsl/gsl_fit.h>

namespace fvpm::verify {

LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() != y.size() || x.size() < 2) throw std::invalid_argument("fit_line: need >= 2 matching points");
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(x.data(), 1, y.data(), 1, x.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  LineFit f;
  f.intercept = c0;
  f.slope = c1;
  // GSL's covariance assumes unit weights; scale it by the residual variance for a real error bar.
  const double dof = static_cast<double>(x.size()) - 2.0;
  f.slope_stderr = dof > 0 ? std::sqrt(cov11 * sumsq / dof) : 0.0;
  return f;
}

LineFit fit_order(const std::vector<double>& h, const std::vector<double>& err) {
  std::vector<double> lh, le;
  for (size_t k = 0; k < h.size(); ++k) {
    lh.push_back(std::log(h[k]));
    le.push_back(std::log(std::abs(err[k])));
  }
  return fit_line(lh, le);
}

}  // namespace fvpm::verify
