// Cost of one adaptive-controller step at a constant round trip d, for the two-stack window
// product (O(1) amortised, with a periodic O(window) flip) and the direct one (O(window) every
// step). The standard time is the mean per step; the per-step percentiles are counters because
// a mean hides the flips, and the flips are what a real-time deadline has to absorb.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "model/adaptive_controller.h"
#include "runtime/deployment_loader.h"

namespace {

using tether::model::AdaptivePredictiveController;
using tether::model::ControllerCoreConfig;
using tether::model::PredictorKind;
using tether::model::Vec6;

constexpr double kPi = 3.14159265358979323846;
// A power of two so k % kStateRing is cheap; long enough (4.096 s at 1 kHz) that the slowest
// sinusoid is well below the controller's bandwidth.
constexpr long kStateRing = 4096;
// Bounds the per-step sample buffer (32 MiB) however many iterations the library asks for.
constexpr benchmark::IterationCount kMaxSamples = 1 << 22;

// The paper's gains and known dynamics: timing depends on them only through the window length
// and the matrix exponentials, but realistic values keep the exponentials' scaling realistic.
// Loaded once: YAML parsing would otherwise repeat for every run the library makes.
const ControllerCoreConfig& paper_core() {
  static const ControllerCoreConfig core =
      tether::runtime::load_deployment(std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml",
                                       {})
          .controller.core_config();
  return core;
}

// Precomputed so the timed loop does no trig. Each position state gets a sinusoid with a whole
// number of cycles over the ring (no jump at the wrap) and its velocity partner the exact
// derivative, so the observer sees a consistent, slowly varying trajectory. Amplitudes stay in
// 1e-3..1e-2 like the paper's motions near x = -0.05 m.
std::vector<Vec6> make_states(double period_s) {
  const double span_s = static_cast<double>(kStateRing) * period_s;
  const double amplitude[3] = {5e-3, 2e-3, 1e-3};  // x_s, alpha_p x_s - x_m, x_m - x_t
  const double offset[3] = {-0.05, 0.0, 0.0};
  const double phase[3] = {0.0, 0.7, 1.9};
  std::vector<Vec6> states(kStateRing);
  for (long i = 0; i < kStateRing; ++i) {
    const double t = static_cast<double>(i) * period_s;
    for (int p = 0; p < 3; ++p) {
      const double w = 2.0 * kPi * static_cast<double>(p + 1) / span_s;
      states[static_cast<std::size_t>(i)](2 * p) =
          offset[p] + amplitude[p] * std::sin(w * t + phase[p]);
      states[static_cast<std::size_t>(i)](2 * p + 1) =
          amplitude[p] * w * std::cos(w * t + phase[p]);
    }
  }
  return states;
}

const Vec6& state_at(const std::vector<Vec6>& states, long k) {
  return states[static_cast<std::size_t>(k & (kStateRing - 1))];
}

// Starts the controller at k0 and runs it until the window of commands in flight is full and
// the two-stack product has been through at least one flip at the steady window length (the
// first flip after start() covers the whole pre-filled ring, not the steady window). Returns
// the next k to step.
long start_and_warm_up(AdaptivePredictiveController& ctl, const std::vector<Vec6>& states, long k0,
                       double delay_s, double period_s) {
  const long in_flight = static_cast<long>(std::ceil(delay_s / period_s));
  const long warm = 2 * in_flight + 100;
  ctl.start(k0);
  long k = k0;
  for (; k < k0 + warm; ++k) {
    ctl.step(k, state_at(states, k), static_cast<double>(k) * period_s - delay_s);
  }
  return k;
}

double percentile_us(std::vector<std::int64_t>& ns, double fraction) {
  if (ns.empty()) return 0.0;
  const auto idx = static_cast<std::size_t>(fraction * static_cast<double>(ns.size() - 1));
  std::nth_element(ns.begin(), ns.begin() + static_cast<std::ptrdiff_t>(idx), ns.end());
  return static_cast<double>(ns[idx]) * 1e-3;
}

void controller_step(benchmark::State& state, PredictorKind predictor) {
  const double delay_s = static_cast<double>(state.range(0)) * 1e-3;
  ControllerCoreConfig cfg;
  try {
    cfg = paper_core();
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  cfg.predictor = predictor;
  cfg.known_delay = nullptr;  // hold mode: the constant round trip is held for the future
  // Margin so m_k = t_k - d is never clamped by rounding and the ring covers the window.
  cfg.max_round_trip_s = delay_s + 0.05;
  const double Ts = cfg.period_s;

  const std::vector<Vec6> states = make_states(Ts);
  AdaptivePredictiveController ctl(cfg);
  long k = start_and_warm_up(ctl, states, 0, delay_s, Ts);

  // Allocated before the loop: the timed region must not touch the heap.
  std::vector<std::int64_t> ns(
      static_cast<std::size_t>(std::min(state.max_iterations, kMaxSamples)));
  std::size_t n = 0;
  std::int64_t restarts = 0;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const auto& out = ctl.step(k, state_at(states, k), static_cast<double>(k) * Ts - delay_s);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(out.u);
    if (n < ns.size())
      ns[n++] = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0).count();
    ++k;
    // X is synthetic, so nothing ties u to the plant. Should it ever stop being finite, the
    // window would carry NaN for a whole round trip and time a path no real run takes:
    // restart untimed instead, and say so in a counter.
    if (!out.u.allFinite()) {
      state.PauseTiming();
      ++restarts;
      k = start_and_warm_up(ctl, states, k, delay_s, Ts);
      state.ResumeTiming();
    }
  }

  ns.resize(n);
  // Max first: nth_element reorders the samples but keeps the set, so order does not matter.
  const double max_us =
      ns.empty() ? 0.0 : static_cast<double>(*std::max_element(ns.begin(), ns.end())) * 1e-3;
  state.counters["p50_us"] = percentile_us(ns, 0.50);
  state.counters["p99_us"] = percentile_us(ns, 0.99);
  state.counters["max_us"] = max_us;
  state.counters["window"] = static_cast<double>(std::ceil(delay_s / Ts));
  state.counters["restarts"] = static_cast<double>(restarts);
  state.counters["clamps"] = static_cast<double>(ctl.horizon_clamps());
}

void BM_ControllerStep(benchmark::State& state) {
  controller_step(state, PredictorKind::kTwoStack);
}
void BM_ControllerStepDirect(benchmark::State& state) {
  controller_step(state, PredictorKind::kDirect);
}

// 0.3 s per repetition: at ~1000-step windows that is still dozens of flips per repetition,
// and keeps ten benchmarks x five repetitions well inside the suite's minute.
BENCHMARK(BM_ControllerStep)
    ->Arg(0)
    ->Arg(20)
    ->Arg(100)
    ->Arg(200)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.3);
BENCHMARK(BM_ControllerStepDirect)
    ->Arg(0)
    ->Arg(20)
    ->Arg(100)
    ->Arg(200)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(0.3);

}  // namespace
