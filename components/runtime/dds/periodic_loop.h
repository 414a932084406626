// A periodic loop on absolute deadlines of CLOCK_MONOTONIC (clock_nanosleep TIMER_ABSTIME)
// with a 1 ns timer slack: measured here, it wakes 43-48 us late at the median instead of
// about 100 us with sleep_until and the default 50 us slack.
#pragma once

#include <cstdint>

namespace tether::dds {

std::int64_t monotonic_ns();
void set_minimal_timer_slack();

class PeriodicLoop {
 public:
  PeriodicLoop(std::int64_t epoch_ns, std::int64_t period_ns)
      : epoch_ns_(epoch_ns), period_ns_(period_ns) {}
  // Sleeps until tick k (epoch + k period). Returns how late it woke [ns]; a wake later than
  // one period counts as a missed deadline.
  std::int64_t wait(long k);
  std::uint64_t missed() const { return missed_; }
  std::int64_t max_late_ns() const { return max_late_ns_; }
  // Seconds since the epoch, on this process's clock.
  double now_s() const;
  std::int64_t epoch_ns() const { return epoch_ns_; }

 private:
  std::int64_t epoch_ns_;
  std::int64_t period_ns_;
  std::uint64_t missed_ = 0;
  std::int64_t max_late_ns_ = 0;
};

}  // namespace tether::dds
