// Tracking metrics of a run, as controller-math §10 defines them: physical time, 1 ms
// samples, t >= metrics_from_s; x_t is the delay-free tool driven by the true forces.
#pragma once

#include <cmath>
#include <utility>
#include <vector>

namespace tether::runtime {

class RmsMax {
 public:
  void add(double e) {
    sum_sq_ += e * e;
    max_ = std::max(max_, std::abs(e));
    ++n_;
  }
  double rms() const { return n_ ? std::sqrt(sum_sq_ / static_cast<double>(n_)) : 0.0; }
  double max() const { return max_; }
  long count() const { return n_; }

 private:
  double sum_sq_ = 0.0;
  double max_ = 0.0;
  long n_ = 0;
};

struct TrackingMetrics {
  RmsMax xm_minus_xs;         // x_m - alpha_p x_s
  RmsMax xm_minus_xt;         // x_m - x_t
  RmsMax fh_minus_fe;         // f_h - alpha_f f_e while in contact
  RmsMax fh_minus_fe_steady;  // the same over the steady-contact windows
  RmsMax delay_model_error;   // measured m - the model's prediction of it
  double first_contact_s = -1.0;
};

}  // namespace tether::runtime
