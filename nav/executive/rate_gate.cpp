#include "nav/executive/rate_gate.hpp"

namespace bipednav::nav {

bool RateGate::Due(double now) {
  if (forced_ || !started_ || now < next_ - period_ - kEpsilon) {
    // Forced, first call, or time went backwards by more than a period: run now, re-lock.
    forced_ = false;
    started_ = true;
    next_ = now + period_;
    return true;
  }
  if (now + kEpsilon < next_) return false;
  next_ += period_;
  if (next_ + kEpsilon <= now) next_ = now + period_;  // missed a whole period: re-lock
  return true;
}

}  // namespace bipednav::nav
