#include "runtime/monitor/stream_ring.h"

#include <algorithm>
#include <stdexcept>

namespace tether::monitor {

StreamRing::StreamRing(std::string name, std::vector<std::string> columns, std::size_t capacity)
    : name_(std::move(name)), columns_(std::move(columns)), capacity_(capacity) {
  if (capacity_ == 0 || columns_.empty()) {
    throw std::invalid_argument("stream " + name_ + ": needs a capacity and columns");
  }
  t_.resize(capacity_);
  v_.resize(capacity_ * columns_.size());
}

void StreamRing::push(double t, const float* v) {
  if (size_ > 0) t = std::max(t, last_time());
  const std::size_t slot = pushed_ % capacity_;
  t_[slot] = t;
  std::copy(v, v + columns_.size(), &v_[slot * columns_.size()]);
  ++pushed_;
  if (size_ < capacity_) ++size_;
}

std::uint64_t StreamRing::lower_bound(double t) const {
  std::uint64_t lo = first(), hi = pushed_;
  while (lo < hi) {
    const std::uint64_t mid = lo + (hi - lo) / 2;
    if (time(mid) < t) {
      lo = mid + 1;
    } else {
      hi = mid;
    }
  }
  return lo;
}

}  // namespace tether::monitor
