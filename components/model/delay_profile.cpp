#include "model/delay_profile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>

namespace tether::model {

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559005768;
constexpr std::size_t kNoSegment = std::numeric_limits<std::size_t>::max();

// Nine significant digits hide summation noise (0.7000000000000001) yet keep parameters
// exact enough to recognise; to_chars ignores the global locale, so scripts can parse logs.
std::string format(double x) {
  char buffer[32];
  const auto result =
      std::to_chars(buffer, buffer + sizeof(buffer), x, std::chars_format::general, 9);
  return std::string(buffer, result.ptr);
}

void require(bool condition, const std::string& message) {
  if (!condition) throw std::invalid_argument(message);
}

}  // namespace

ConstantDelay::ConstantDelay(double seconds) : seconds_(seconds) {
  require(std::isfinite(seconds) && seconds >= 0.0,
          "ConstantDelay: delay must be finite and >= 0, got " + format(seconds));
}

std::string ConstantDelay::describe() const {
  return "constant " + format(seconds_) + " s";
}

CosineDelay::CosineDelay(double mean, double amplitude, double period_s, double phase_rad)
    : mean_(mean),
      amplitude_(amplitude),
      period_s_(period_s),
      phase_rad_(phase_rad),
      omega_(kTwoPi / period_s) {
  require(std::isfinite(mean) && std::isfinite(amplitude) && std::isfinite(period_s) &&
              std::isfinite(phase_rad),
          "CosineDelay: parameters must be finite");
  require(period_s > 0.0, "CosineDelay: period must be > 0, got " + format(period_s));
  require(std::fabs(amplitude) <= mean, "CosineDelay: |amplitude| " + format(amplitude) +
                                            " exceeds mean " + format(mean) +
                                            ", the delay would go negative");
}

double CosineDelay::value(double t) const noexcept {
  return mean_ - amplitude_ * std::cos(omega_ * t + phase_rad_);
}

double CosineDelay::rate(double t) const noexcept {
  return amplitude_ * omega_ * std::sin(omega_ * t + phase_rad_);
}

void CosineDelay::value_rate(double t, double& value_out, double& rate_out) const noexcept {
  double sin_x = 0.0;
  double cos_x = 0.0;
  ::sincos(omega_ * t + phase_rad_, &sin_x, &cos_x);
  value_out = mean_ - amplitude_ * cos_x;
  rate_out = amplitude_ * omega_ * sin_x;
}

std::string CosineDelay::describe() const {
  return "cosine " + format(mean_) + " - " + format(amplitude_) + "*cos(2*pi*t/" +
         format(period_s_) + " + " + format(phase_rad_) + ") s";
}

ExpressionDelay::ExpressionDelay(Expression expression) : expression_(std::move(expression)) {}

std::string ExpressionDelay::describe() const {
  return "expression " + expression_.text() + " s";
}

TraceDelay::TraceDelay(std::vector<double> rtt_seconds, double offset_s, bool loop)
    : values_(std::move(rtt_seconds)),
      sample_count_(values_.size()),
      offset_s_(offset_s),
      loop_(loop) {
  require(!values_.empty(), "TraceDelay: empty trace");
  require(std::isfinite(offset_s), "TraceDelay: offset must be finite");
  times_.reserve(values_.size() + 1);
  double elapsed = 0.0;
  for (std::size_t k = 0; k < values_.size(); ++k) {
    const double rtt = values_[k];
    require(std::isfinite(rtt) && rtt >= 0.0, "TraceDelay: sample " + std::to_string(k) +
                                                  " must be finite and >= 0, got " + format(rtt));
    times_.push_back(elapsed);
    elapsed += rtt;
  }
  if (loop_) {
    times_.push_back(elapsed);
    values_.push_back(values_.front());
  }
}

TraceDelay::Segment TraceDelay::locate(double t) const noexcept {
  double x = t + offset_s_;
  if (std::isnan(x)) return {kNoSegment, x, true};
  const double end = times_.back();
  if (loop_) {
    if (!std::isfinite(x)) return {kNoSegment, x, true};
    if (end <= 0.0) return {times_.size() - 1, x, true};  // every RTT is 0
    x = std::fmod(x, end);
    if (x < 0.0) x += end;
    // Rounding can land exactly on the period; that point is sample 0 of the next lap.
    if (x >= end) x = 0.0;
  } else {
    if (x < times_.front()) return {0, x, true};
    if (x >= end) return {times_.size() - 1, x, true};
  }
  // upper_bound skips zero-length segments left by zero RTTs, so times_[i + 1] > times_[i].
  const auto after = std::upper_bound(times_.begin(), times_.end(), x);
  return {static_cast<std::size_t>(after - times_.begin()) - 1, x, false};
}

double TraceDelay::value(double t) const noexcept {
  const Segment s = locate(t);
  if (s.index == kNoSegment) return std::numeric_limits<double>::quiet_NaN();
  if (s.held) return values_[s.index];
  const double t_a = times_[s.index];
  const double t_b = times_[s.index + 1];
  const double v_a = values_[s.index];
  const double v_b = values_[s.index + 1];
  return v_a + (s.x - t_a) / (t_b - t_a) * (v_b - v_a);
}

double TraceDelay::rate(double t) const noexcept {
  const Segment s = locate(t);
  if (s.index == kNoSegment) return std::numeric_limits<double>::quiet_NaN();
  if (s.held) return 0.0;
  return (values_[s.index + 1] - values_[s.index]) / (times_[s.index + 1] - times_[s.index]);
}

std::string TraceDelay::describe() const {
  return "trace of " + std::to_string(sample_count_) + " RTT samples over " +
         format(times_.back()) + " s, offset " + format(offset_s_) + " s, " +
         (loop_ ? "looping" : "holding the last value");
}

ScaledDelay::ScaledDelay(std::shared_ptr<const DelayProfile> inner, double factor)
    : inner_(std::move(inner)), factor_(factor) {
  require(inner_ != nullptr, "ScaledDelay: null inner profile");
  require(std::isfinite(factor) && factor >= 0.0,
          "ScaledDelay: factor must be finite and >= 0, got " + format(factor));
}

std::string ScaledDelay::describe() const {
  return format(factor_) + " x (" + inner_->describe() + ")";
}

namespace {
// The steps in one period when the period is a whole number of them (the samples after it
// repeat those of the first period), else "all of them".
std::uint64_t period_steps(const DelayProfile& profile, double dt) {
  constexpr std::uint64_t kAll = std::numeric_limits<std::uint64_t>::max();
  const double n = profile.period_s() / dt;
  if (!(n >= 1.0) || n > 1e9) return kAll;
  const double whole = std::round(n);
  return std::fabs(n - whole) <= 1e-9 * whole ? static_cast<std::uint64_t>(whole) : kAll;
}
}  // namespace

ProfileExtremes sample_extremes(const DelayProfile& profile, double t0, double t1, double dt) {
  require(std::isfinite(t0) && std::isfinite(t1) && std::isfinite(dt),
          "sample_extremes: bounds and step must be finite");
  require(t1 >= t0, "sample_extremes: t1 < t0");
  require(dt > 0.0, "sample_extremes: step must be > 0");
  const double span = (t1 - t0) / dt;
  // The loader allows 1e9 ticks, and a relay's profile is checked a second past the run's end
  // (runtime/config/shorthand.cpp): room for both, so that no allowed run fails here.
  require(span <= 1.001e9, "sample_extremes: more than 1.001e9 samples");
  // The slack absorbs rounding in (t1 - t0) / dt so that t1 = t0 + n dt counts n steps.
  const auto steps = static_cast<std::uint64_t>(std::floor(span * (1.0 + 1e-12)));

  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  ProfileExtremes out{std::numeric_limits<double>::infinity(),
                      -std::numeric_limits<double>::infinity(),
                      -std::numeric_limits<double>::infinity(), t0};
  bool value_nan = false;
  bool rate_nan = false;
  const auto visit = [&](double t) {
    const double v = profile.value(t);
    const double r = profile.rate(t);
    if (std::isnan(v)) {
      value_nan = true;
    } else {
      out.min_value = std::min(out.min_value, v);
      out.max_value = std::max(out.max_value, v);
    }
    if (rate_nan) return;
    if (std::isnan(r)) {
      rate_nan = true;
      out.max_rate = kNaN;
      out.t_at_max_rate = t;
    } else if (r > out.max_rate) {
      out.max_rate = r;
      out.t_at_max_rate = t;
    }
  };
  const std::uint64_t visited = std::min(steps, period_steps(profile, dt));
  for (std::uint64_t k = 0; k <= visited; ++k) {
    visit(std::min(t0 + static_cast<double>(k) * dt, t1));
  }
  if (t0 + static_cast<double>(visited) * dt < t1) visit(t1);
  if (value_nan) out.min_value = out.max_value = kNaN;
  return out;
}

}  // namespace tether::model
