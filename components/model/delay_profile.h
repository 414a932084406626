// Time-varying network delays tau(t) >= 0, in seconds, indexed by ARRIVAL time: what arrives
// at time t left at t - tau(t). The indexing matters because the paper's causality condition
// is d tau/dt < 1 in this convention (a later arrival never overtakes an earlier one).
// value() and rate() run in the 1 kHz loop, so none of the implementations allocates there.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "model/expression.h"

namespace tether::model {

class DelayProfile {
 public:
  virtual ~DelayProfile() = default;
  virtual double value(double t) const noexcept = 0;  // seconds, >= 0 expected
  virtual double rate(double t) const noexcept = 0;   // d tau / dt
  // Both at one t, equal to value(t) and rate(t) bit for bit: the relay's arrival and the
  // known delay's Newton steps need both at every iterate, and a profile may share the work.
  virtual void value_rate(double t, double& value_out, double& rate_out) const noexcept {
    value_out = value(t);
    rate_out = rate(t);
  }
  virtual std::string describe() const = 0;  // human-readable, for logs/summary
  // P > 0 when value(t + P) = value(t) and rate(t + P) = rate(t) for every t; 0 when the
  // profile is not known to repeat. sample_extremes() then samples one period, not the run.
  virtual double period_s() const noexcept { return 0.0; }
};

class ConstantDelay final : public DelayProfile {
 public:
  // Throws std::invalid_argument unless seconds is finite and >= 0.
  explicit ConstantDelay(double seconds);
  double value(double) const noexcept override { return seconds_; }
  double rate(double) const noexcept override { return 0.0; }
  std::string describe() const override;

 private:
  double seconds_;
};

// tau = mean - amplitude * cos(2 pi t / period + phase). The paper uses mean = amplitude = 0.1,
// period = 20, phase = 0, which starts at zero delay and peaks at 0.2 s.
class CosineDelay final : public DelayProfile {
 public:
  // Throws std::invalid_argument on non-finite parameters, period_s <= 0, or
  // |amplitude| > mean (the delay would go negative).
  CosineDelay(double mean, double amplitude, double period_s, double phase_rad);
  double value(double t) const noexcept override;
  double rate(double t) const noexcept override;
  // One sincos for both (glibc's sincos is its sin and cos, bit for bit).
  void value_rate(double t, double& value_out, double& rate_out) const noexcept override;
  std::string describe() const override;
  double period_s() const noexcept override { return period_s_; }

 private:
  double mean_;
  double amplitude_;
  double period_s_;
  double phase_rad_;
  double omega_;  // 2 pi / period
};

// The formula is not checked for tau >= 0 here (it cannot be in general); configuration-time
// validation uses sample_extremes() over the run's horizon instead.
class ExpressionDelay final : public DelayProfile {
 public:
  explicit ExpressionDelay(Expression expression);
  double value(double t) const noexcept override { return expression_.evaluate(t).value; }
  double rate(double t) const noexcept override { return expression_.evaluate(t).rate; }
  std::string describe() const override;

 private:
  Expression expression_;
};

// A measured round-trip-time trace. Sample k sits at t_k = sum of the RTTs before it
// (t_0 = 0), because each round trip starts when the previous one returns; between samples
// the profile is linear, and rate() is the slope of the segment containing t (the right-hand
// one at a sample). value(t) = trace(t + offset_s).
//   loop == false: before t_0 the first value holds, after the last sample the last value.
//   loop == true:  the trace repeats with period T = sum of ALL the RTTs, i.e. the time at
//                  which sample n (= sample 0 of the next lap) would be taken; the closing
//                  segment ramps linearly from the last sample back to the first, so the
//                  profile stays continuous across the wrap.
// Lookup is a binary search over precomputed sample times: O(log n), no allocation.
class TraceDelay final : public DelayProfile {
 public:
  // Throws std::invalid_argument on an empty vector, a negative or non-finite sample, or a
  // non-finite offset.
  TraceDelay(std::vector<double> rtt_seconds, double offset_s, bool loop);
  double value(double t) const noexcept override;
  double rate(double t) const noexcept override;
  std::string describe() const override;
  double period_s() const noexcept override { return loop_ ? times_.back() : 0.0; }

 private:
  struct Segment {
    std::size_t index;  // times_[index] <= x < times_[index + 1], or the held end point
    double x;           // trace time
    bool held;
  };
  Segment locate(double t) const noexcept;

  std::vector<double> times_;
  std::vector<double> values_;  // when looping, ends with a copy of values_[0] at time T
  std::size_t sample_count_;    // as given, without the closing copy
  double offset_s_;
  bool loop_;
};

// factor * inner, e.g. a one-way delay tau1 = d / 2 from a round-trip profile d.
class ScaledDelay final : public DelayProfile {
 public:
  // Throws std::invalid_argument on a null inner profile or a negative or non-finite factor.
  ScaledDelay(std::shared_ptr<const DelayProfile> inner, double factor);
  double value(double t) const noexcept override { return factor_ * inner_->value(t); }
  double rate(double t) const noexcept override { return factor_ * inner_->rate(t); }
  void value_rate(double t, double& value_out, double& rate_out) const noexcept override {
    inner_->value_rate(t, value_out, rate_out);
    value_out *= factor_;
    rate_out *= factor_;
  }
  std::string describe() const override;
  double period_s() const noexcept override { return inner_->period_s(); }

 private:
  std::shared_ptr<const DelayProfile> inner_;
  double factor_;
};

// Largest value and largest rate sampled on [t0, t1] at step dt (used by configuration-time
// validation, e.g. the paper's requirement dd/dt < 1, and to size buffers).
struct ProfileExtremes {
  double min_value;
  double max_value;
  double max_rate;
  double t_at_max_rate;  // first sample time attaining max_rate
};

// Samples t0, t0 + dt, ... and t1 itself. A NaN sample makes the matching field NaN (and
// t_at_max_rate the first such time) so a check like `max_rate < 1` fails instead of passing.
// Sampling can miss features narrower than dt, such as a short steep segment of a trace.
// A periodic profile (period_s() > 0) whose period is a whole number of steps repeats its
// samples, so only t0 .. t0 + period and t1 are visited: a restarted component validates an
// hour-long deployment in microseconds, not in the 0.7 s the whole hour's samples took.
// Throws std::invalid_argument on non-finite bounds, t1 < t0, dt <= 0, or more than 1.001e9
// samples (the loader's 1e9 ticks and a second).
ProfileExtremes sample_extremes(const DelayProfile& profile, double t0, double t1, double dt);

}  // namespace tether::model
