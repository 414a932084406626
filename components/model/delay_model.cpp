#include "model/delay_model.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tether::model {

RoundTripEstimator::RoundTripEstimator(double period_s, StampResolution resolution,
                                       std::size_t history)
    : period_s_(period_s),
      resolution_(resolution),
      t_(std::max<std::size_t>(history, 2)),
      m_hist_(std::max<std::size_t>(history, 2)) {}

double RoundTripEstimator::accept(double t_k, double raw) {
  double m = raw;
  if (!std::isfinite(m)) {
    ++counters_.invalid;
    m = has_value() ? m_ : t_k;  // never let a NaN reach the controller
  }
  if (m > t_k) {
    ++counters_.from_future;
    m = t_k;
  }
  if (has_value() && m < m_) {
    ++counters_.non_monotonic;
    m = m_;
  }
  m_ = m;
  t_[slot(count_)] = t_k;
  m_hist_[slot(count_)] = m_;
  ++count_;
  return m_;
}

double RoundTripEstimator::update(double t_k, const CommandEcho& echo) {
  const double raw = resolution_ == StampResolution::kSubSample
                         ? echo.sent_at + (echo.sample_time - echo.applied_at)
                         : echo.sent_at;
  return accept(t_k, raw);
}

double RoundTripEstimator::hold(double t_k) {
  ++counters_.held;
  return accept(t_k, has_value() ? m_ : std::numeric_limits<double>::quiet_NaN());
}

double RoundTripEstimator::rate(std::size_t window) const {
  const std::size_t n = std::min(count_, t_.size());
  if (n < 2) return 0.0;
  const std::size_t w = std::min(window, n - 1);
  const std::size_t b = count_ - 1;
  const std::size_t a = b - w;
  const double dt = t_[slot(b)] - t_[slot(a)];
  if (!(dt > 0.0)) return 0.0;
  return 1.0 - (m_hist_[slot(b)] - m_hist_[slot(a)]) / dt;
}

double RoundTripEstimator::past_q(double s) const {
  const std::size_t n = std::min(count_, t_.size());
  if (n < 2) return std::numeric_limits<double>::quiet_NaN();
  // Newest first: find the first step whose m reached s; interpolate with the one before.
  for (std::size_t back = 0; back + 1 < n; ++back) {
    const std::size_t i = count_ - 1 - back;
    const double m1 = m_hist_[slot(i)];
    const double m0 = m_hist_[slot(i - 1)];
    if (m0 < s && s <= m1) {
      const double t1 = t_[slot(i)];
      const double t0 = t_[slot(i - 1)];
      return t0 + (t1 - t0) * (s - m0) / (m1 - m0);
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

double RoundTripEstimator::past_qdot(double s) const {
  const std::size_t n = std::min(count_, t_.size());
  for (std::size_t back = 0; back + 1 < n; ++back) {
    const std::size_t i = count_ - 1 - back;
    const double m1 = m_hist_[slot(i)];
    const double m0 = m_hist_[slot(i - 1)];
    if (m0 < s && s <= m1) return (t_[slot(i)] - t_[slot(i - 1)]) / (m1 - m0);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace tether::model
