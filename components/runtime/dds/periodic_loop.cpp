#include "runtime/dds/periodic_loop.h"

#include <sys/prctl.h>
#include <time.h>

#include <cerrno>

namespace tether::dds {

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void set_minimal_timer_slack() {
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
}

std::int64_t PeriodicLoop::wait(long k) {
  const std::int64_t deadline = epoch_ns_ + k * period_ns_;
  timespec ts{};
  ts.tv_sec = deadline / 1'000'000'000;
  ts.tv_nsec = deadline % 1'000'000'000;
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
  const std::int64_t late = monotonic_ns() - deadline;
  if (late > period_ns_) ++missed_;
  if (late > max_late_ns_) max_late_ns_ = late;
  return late;
}

double PeriodicLoop::now_s() const {
  return static_cast<double>(monotonic_ns() - epoch_ns_) * 1e-9;
}

}  // namespace tether::dds
