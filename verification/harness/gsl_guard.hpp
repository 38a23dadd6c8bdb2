#pragma once
// GSL's default error handler aborts the process; the harness reports failures itself (status
// codes or exceptions), so its GSL calls run with the handler off for the guard's lifetime.
#include <gsl/gsl_errno.h>

namespace fvpm::verify {

struct GslHandlerOff {
  gsl_error_handler_t* old;
  GslHandlerOff() : old(gsl_set_error_handler_off()) {}
  ~GslHandlerOff() { gsl_set_error_handler(old); }
  GslHandlerOff(const GslHandlerOff&) = delete;
  GslHandlerOff& operator=(const GslHandlerOff&) = delete;
};

}  // namespace fvpm::verify
