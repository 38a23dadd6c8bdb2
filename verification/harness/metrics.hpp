#pragma once
// Fits and reductions shared by the verification cases.
#include <vector>

namespace fvpm::verify {

struct LineFit {
  double slope = 0, intercept = 0, slope_stderr = 0;
};

// Least-squares line y = intercept + slope x (GSL gsl_fit_linear), with the slope's standard error.
LineFit fit_line(const std::vector<double>& x, const std::vector<double>& y);

// Observed order p of err ~ C h^p: line fit of log err against log h.
LineFit fit_order(const std::vector<double>& h, const std::vector<double>& err);

}  // namespace fvpm::verify
