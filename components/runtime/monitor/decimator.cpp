#include "runtime/monitor/decimator.h"

#include <stdexcept>

namespace tether::monitor {

Decimator::Decimator(double b, std::int64_t k0, std::size_t count, std::size_t columns)
    : b_(b), k0_(k0), count_(count), cols_(columns), cells_(count * columns) {
  if (!(b > 0)) throw std::invalid_argument("decimator: bucket width must be > 0");
}

void Decimator::add(double t, const float* v) {
  const std::int64_t k = bucket_of(t, b_) - k0_;
  if (k < 0 || static_cast<std::size_t>(k) >= count_) return;
  ++samples_;
  Cell* c = &cells_[static_cast<std::size_t>(k) * cols_];
  for (std::size_t j = 0; j < cols_; ++j, ++c) {
    const float x = v[j];
    if (!std::isfinite(x)) continue;
    if (x < c->min) {
      c->min = x;
      c->t_min = t;
    }
    if (x > c->max) {
      c->max = x;
      c->t_max = t;
    }
    ++c->n;
  }
}

float Decimator::first(std::size_t bucket, std::size_t col) const {
  const Cell& c = cell(bucket, col);
  if (c.n == 0) return std::numeric_limits<float>::quiet_NaN();
  return c.t_min <= c.t_max ? c.min : c.max;
}

float Decimator::second(std::size_t bucket, std::size_t col) const {
  const Cell& c = cell(bucket, col);
  if (c.n == 0) return std::numeric_limits<float>::quiet_NaN();
  return c.t_min <= c.t_max ? c.max : c.min;
}

}  // namespace tether::monitor
