// Tracking metrics of a run: physical time, one sample per tick, t >= metrics_from_s, over
// the recording's columns (x_m, x_s, x_t, f_h, f_e, active, delay_model_error; a metric
// whose columns a graph does not record is null). x_t is the delay-free tool driven by the
// true forces. One definition for both runtimes: it reads recording rows.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "runtime/config/deployment.h"
#include "runtime/record/layout.h"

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

// One axis' tracking (on one axis, the run's).
struct AxisMetrics {
  RmsMax xm_minus_xs;         // x_m - alpha_p x_s
  RmsMax fh_minus_fe;         // f_h - alpha_f f_e while in contact
  RmsMax fh_minus_fe_steady;  // the same over the steady-contact windows
};

struct TrackingMetrics {
  RmsMax xm_minus_xs;         // x_m - alpha_p x_s (more axes: its Euclidean norm)
  RmsMax xm_minus_xt;         // x_m - x_t
  RmsMax fh_minus_fe;         // f_h - alpha_f f_e while in contact (more axes: the norm)
  RmsMax fh_minus_fe_steady;  // the same over the steady-contact windows
  RmsMax delay_model_error;   // measured m - the model's prediction of it
  RmsMax contact_force;       // |f_e| while in contact: the force along the walls' normals
  double first_contact_s = -1.0;
  // More axes than one: each axis' own (x_m.i, x_s.i, f_h.i, f_e.i); empty on one.
  std::vector<AxisMetrics> axes;
};

class MetricsAccumulator {
 public:
  MetricsAccumulator(const RecordingLayout& layout, const Deployment& d);
  void add(const double* row);  // allocation-free
  const TrackingMetrics& metrics() const { return m_; }

 private:
  static constexpr std::size_t kNone = RecordingLayout::kNone;
  struct AxisColumns {
    std::size_t xm, xs, fh, fe;
  };
  // The tracking and force figures of a row; true while in contact. `counted`: past
  // metrics_from_s.
  bool add_one_axis(const double* r, double t, bool counted);
  bool add_axes(const double* r, double t, bool counted);
  void add_steady(RmsMax& steady, double t, double e) const;

  const Deployment& d_;
  std::size_t t_, xm_, xs_, xt_, fh_, fe_, active_, dme_;
  std::vector<AxisColumns> axis_columns_;  // more axes than one
  TrackingMetrics m_;
};

}  // namespace tether::runtime
