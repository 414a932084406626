// Min/max decimation per pixel bucket. Time is cut into buckets of width b aligned at t = 0
// (bucket k covers [k b, (k+1) b)), so every stream of a chart shares one grid. Each bucket
// keeps, per column, its minimum and maximum in the order they occurred: drawn as two points,
// a one-sample spike survives at any zoom. Nothing is ever skipped: every sample is read.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace tether::monitor {

class Decimator {
 public:
  // Buckets k0 .. k0 + count - 1 of width b seconds, over `columns` values per sample.
  Decimator(double b, std::int64_t k0, std::size_t count, std::size_t columns);

  static std::int64_t bucket_of(double t, double b) {
    return static_cast<std::int64_t>(std::floor(t / b + 1e-9));
  }
  double bucket_width() const { return b_; }
  std::int64_t first_bucket() const { return k0_; }
  std::size_t buckets() const { return count_; }
  std::size_t columns() const { return cols_; }

  // One sample; samples outside the buckets are ignored. Non-finite values are ignored too
  // (a NaN would poison min/max), so a bucket of only NaNs stays empty.
  void add(double t, const float* v);

  bool has(std::size_t bucket, std::size_t col) const { return cell(bucket, col).n > 0; }
  // The two values of a bucket in time order (min first if it came first); NaN when empty.
  float first(std::size_t bucket, std::size_t col) const;
  float second(std::size_t bucket, std::size_t col) const;
  std::uint64_t samples() const { return samples_; }

 private:
  struct Cell {
    float min = std::numeric_limits<float>::infinity();
    float max = -std::numeric_limits<float>::infinity();
    double t_min = 0.0;
    double t_max = 0.0;
    std::uint32_t n = 0;
  };
  const Cell& cell(std::size_t bucket, std::size_t col) const {
    return cells_[bucket * cols_ + col];
  }

  double b_;
  std::int64_t k0_;
  std::size_t count_;
  std::size_t cols_;
  std::vector<Cell> cells_;
  std::uint64_t samples_ = 0;
};

}  // namespace tether::monitor
