// One stream of the monitor: a fixed-capacity ring of rows (a time and K float columns),
// allocated once. Pushing never allocates, so the DDS listener that feeds it at 1 kHz stays
// allocation-free; the oldest rows are overwritten once the ring is full. Not thread-safe by
// itself: MonitorStore serialises access.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace tether::monitor {

class StreamRing {
 public:
  StreamRing(std::string name, std::vector<std::string> columns, std::size_t capacity);

  // Appends a row. `v` holds columns().size() values. A time older than the newest row is
  // clamped to it (times must be non-decreasing for the bucket search; a restarted producer
  // can repeat a stamp).
  void push(double t, const float* v);

  const std::string& name() const { return name_; }
  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t capacity() const { return capacity_; }
  // Rows ever pushed; row i (absolute) is held while i >= pushed() - size().
  std::uint64_t pushed() const { return pushed_; }
  std::size_t size() const { return size_; }
  std::uint64_t first() const { return pushed_ - size_; }
  bool empty() const { return size_ == 0; }

  double time(std::uint64_t i) const { return t_[i % capacity_]; }
  float value(std::uint64_t i, std::size_t col) const {
    return v_[(i % capacity_) * columns_.size() + col];
  }
  const float* row(std::uint64_t i) const { return &v_[(i % capacity_) * columns_.size()]; }
  double last_time() const { return size_ ? time(pushed_ - 1) : 0.0; }

  // The first held row with time >= t (pushed() when none).
  std::uint64_t lower_bound(double t) const;

 private:
  std::string name_;
  std::vector<std::string> columns_;
  std::size_t capacity_;
  std::vector<double> t_;
  std::vector<float> v_;
  std::uint64_t pushed_ = 0;
  std::size_t size_ = 0;
};

}  // namespace tether::monitor
