// `jitter`: how late a 1 kHz loop wakes, on absolute deadlines k * 1 ms after an epoch.
//   1. std::this_thread::sleep_until(steady_clock) with the thread's default timer slack
//      (inherited; 50 us unless the shell changed it).
//   2. tether::dds::PeriodicLoop (clock_nanosleep TIMER_ABSTIME) after
//      set_minimal_timer_slack() (1 ns), exactly as the components run.
// The two alternate in 1 s blocks (each block on a fresh epoch), so load changes on a shared
// machine hit both alike. Lateness = the clock read right after waking minus the deadline
// (CLOCK_MONOTONIC, which is steady_clock on Linux). No DDS here.
#include "jitter.h"

#include <sys/prctl.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "bench_util.h"
#include "runtime/dds/periodic_loop.h"

namespace tether::bench {
namespace {

constexpr std::int64_t kPeriodNs = 1'000'000;

struct LoopResult {
  std::vector<double> late_us;
  std::uint64_t over_period = 0;  // wakes later than one period
  long slack_ns = 0;
};

// One block of `ticks` wakes with sleep_until, at the slack the thread has now.
void sleep_until_block(long ticks, LoopResult& r) {
  using clock = std::chrono::steady_clock;
  r.slack_ns = prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0);
  const clock::time_point epoch = clock::now() + std::chrono::milliseconds(2);
  for (long k = 0; k < ticks && !g_stop.load(); ++k) {
    const clock::time_point deadline = epoch + std::chrono::nanoseconds(k * kPeriodNs);
    std::this_thread::sleep_until(deadline);
    const auto late =
        std::chrono::duration_cast<std::chrono::nanoseconds>(clock::now() - deadline).count();
    if (late > kPeriodNs) ++r.over_period;
    r.late_us.push_back(static_cast<double>(late) * 1e-3);
  }
}

// One block of `ticks` wakes of PeriodicLoop with the 1 ns slack the components set.
void periodic_loop_block(long ticks, LoopResult& r) {
  dds::set_minimal_timer_slack();
  r.slack_ns = prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0);
  dds::PeriodicLoop loop(dds::monotonic_ns() + 2'000'000, kPeriodNs);
  for (long k = 0; k < ticks && !g_stop.load(); ++k) {
    r.late_us.push_back(static_cast<double>(loop.wait(k)) * 1e-3);
  }
  r.over_period += loop.missed();
}

std::string row(const std::string& name, const LoopResult& r) {
  const Summary s = summarize(r.late_us);
  return "| " + name + " | " + std::to_string(r.slack_ns) + " | " + std::to_string(s.n) + " | " +
         fmt(s.median) + " | " + fmt(s.p99) + " | " + fmt(s.p999) + " | " + fmt(s.max) + " | " +
         std::to_string(r.over_period) + " |";
}

}  // namespace

int jitter(const JitterOptions& o) {
  // Interleaved in 1 s blocks, so both kinds see the same load on a shared machine.
  const long ticks = std::lround(o.seconds * 1e3);
  constexpr long kBlock = 1000;
  std::cerr << "jitter: sleep_until and PeriodicLoop in alternate 1 s blocks, " << o.seconds
            << " s each\n";
  const long default_slack = prctl(PR_GET_TIMERSLACK, 0, 0, 0, 0);
  LoopResult su;
  LoopResult pl;
  su.late_us.reserve(static_cast<std::size_t>(ticks));
  pl.late_us.reserve(static_cast<std::size_t>(ticks));
  for (long done = 0; done < ticks && !g_stop.load(); done += kBlock) {
    const long n = std::min(kBlock, ticks - done);
    prctl(PR_SET_TIMERSLACK, static_cast<unsigned long>(default_slack), 0UL, 0UL, 0UL);
    sleep_until_block(n, su);
    periodic_loop_block(n, pl);
  }
  if (g_stop.load()) return 130;
  std::cout << "## tether-dds-bench jitter: wake-up lateness at 1 kHz, " << fmt(o.seconds, 0)
            << " s each, interleaved in 1 s blocks\n\n"
            << "| loop | timer slack ns | wakes | median µs | p99 µs | p99.9 µs | max µs | "
               "> 1 period late |\n"
            << "|---|---|---|---|---|---|---|---|\n"
            << row("std::this_thread::sleep_until, default slack", su) << "\n"
            << row("tether::dds::PeriodicLoop (clock_nanosleep abs, 1 ns slack)", pl) << "\n";
  return 0;
}

}  // namespace tether::bench
