// Cost of one adaptive-controller step at a constant round trip d, for the two-stack window
// product (O(1) amortised, with a periodic O(window) flip) and the direct one (O(window) every
// step). The standard time is the mean per step (manual time: the step alone, plus one clock
// read, ~30 ns here); the per-step percentiles are counters because a mean hides the flips,
// and the flips are what a real-time deadline has to absorb.
//
// Why the states come from a small closed loop and not from open-loop sinusoids: a step's
// cost depends on its data, because Eigen's matrix exponential squares once per doubling of
// the norm of [A c] Ts, and c carries the command. Fed a trajectory that ignores its commands,
// the controller's prediction runs away within a second or two at d >= 100 ms (u reached 1e12
// to 1e17 N), and each step then costs about five times a normal one. So X_k is the model
// itself at the paper's true free-motion parameters, driven by the controller's own command
// d late and by a slowly varying operator force. Its update is outside the timed region.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <string>
#include <vector>

#include "common/device_params.h"
#include "controller/adaptive_mpc_params.h"
#include "model/adaptive_controller.h"
#include "model/matrix_exp.h"
#include "model/teleop_model.h"
#include "model/window_product.h"
#include "operator/operator.h"
#include "runtime/config/deployment_loader.h"

namespace {

using tether::model::AdaptivePredictiveController;
using tether::model::ControllerCoreConfig;
using tether::model::Mat6;
using tether::model::Mat62;
using tether::model::PredictorKind;
using tether::model::Vec2;
using tether::model::Vec6;

constexpr double kPi = 3.14159265358979323846;
// A power of two so k % kForceRing is a mask; 4.096 s at 1 kHz keeps the operator force slow
// next to the controller's bandwidth.
constexpr long kForceRing = 4096;
// Bounds the per-step sample buffer (32 MiB) however many iterations the library asks for.
constexpr benchmark::IterationCount kMaxSamples = 1 << 22;

// The paper's controller (gains, known dynamics, period) and, for the stand-in plant, its
// operator arm and divergence limits. Loaded and discretised once: the library calls each
// benchmark several times and none of this depends on d.
struct Setup {
  ControllerCoreConfig core;
  // X_{k+1} = Ad X_k + Gu u_{k-D} + forcing[k mod ring]: zero-order hold of X' = A X + B u + b.
  Mat6 Ad = Mat6::Zero();
  Mat62 Gu = Mat62::Zero();
  std::vector<Vec6> forcing;
  Vec6 x0 = Vec6::Zero();
  double max_state = 1.0;  // beyond these the loop is restarted, never timed
  double max_command = 1e4;
};

Setup make_setup() {
  namespace m = tether::model;
  const tether::runtime::Deployment d = tether::runtime::load_deployment(
      std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml", {});
  namespace rt = tether::runtime;
  const auto& master = rt::params_of<tether::DeviceParams>(d, "master");
  const auto& slave = rt::params_of<tether::DeviceParams>(d, "slave");
  Setup s;
  s.core = rt::params_of<tether::AdaptiveMpcParams>(d, "controller")
               .controller(d.period_s)
               .core_config();
  s.max_state = d.divergence.max_position_m;
  s.max_command = d.divergence.max_command_n;
  const double Ts = s.core.period_s;
  const m::TeleopModel model(s.core.known);
  // Free motion: contact would switch the true parameters, and the steady case is what a
  // per-step figure should describe.
  m::UnknownDynamics unknown;
  unknown.arm = rt::params_of<tether::OperatorParams>(d, "operator").arm();
  unknown.environment = m::Impedance{0.0, 0.0, 0.0};
  s.forcing.resize(kForceRing);
  for (long i = 0; i < kForceRing; ++i) {
    // f_h* sweeps the paper's free-motion range, -0.30 .. -0.04 N, once per ring.
    unknown.fh_star = -0.17 + 0.13 * std::sin(2.0 * kPi * static_cast<double>(i) /
                                              static_cast<double>(kForceRing));
    Mat6 A;
    Mat62 B;
    Vec6 b;
    model.build(m::true_theta(s.core.known, unknown), A, B, b);
    // piece_transition's last column is the forced response over Ts to a constant input.
    s.forcing[static_cast<std::size_t>(i)] = m::piece_transition(A, b, Ts).topRightCorner<6, 1>();
    if (i == 0) {
      s.Ad = m::piece_transition(A, Vec6::Zero(), Ts).topLeftCorner<6, 6>();
      for (int c = 0; c < 2; ++c) {
        s.Gu.col(c) = m::piece_transition(A, B.col(c), Ts).topRightCorner<6, 1>();
      }
    }
  }
  // Both devices at the paper's initial -0.05 m, at rest and aligned.
  s.x0 = m::to_state(s.core.known.alpha_p, master.initial_position[0], 0.0,
                     slave.initial_position[0], 0.0, master.initial_position[0], 0.0);
  return s;
}

const Setup& setup() {
  static const Setup s = make_setup();
  return s;
}

// The controller and its stand-in plant with the command delay line of D = d / Ts steps.
class Loop {
 public:
  Loop(const Setup& s, const ControllerCoreConfig& cfg, double delay_s)
      : s_(s),
        ctl_(cfg),
        delay_s_(delay_s),
        period_s_(cfg.period_s),
        line_(static_cast<std::size_t>(std::lround(delay_s / cfg.period_s)) + 1) {}

  // Starts at k0 and runs until the window of commands in flight is full, the two-stack
  // product has flipped at its steady length (the first flip after start() spans the whole
  // pre-filled ring) and the start transient has settled.
  void restart(long k0) {
    ctl_.start(k0);
    x_ = s_.x0;
    std::fill(line_.begin(), line_.end(), Vec2::Zero());
    k_ = k0;
    const long warm = 2 * static_cast<long>(line_.size()) + 2000;
    for (long i = 0; i < warm; ++i) advance(step());
  }

  const tether::model::ControllerStep& step() {
    return ctl_.step(k_, x_, static_cast<double>(k_) * period_s_ - delay_s_);
  }

  void advance(const tether::model::ControllerStep& out) {
    const std::size_t n = line_.size();
    line_[static_cast<std::size_t>(k_) % n] = out.u;
    const Vec2& late = line_[static_cast<std::size_t>(k_ + 1) % n];  // u_{k-D}
    x_ = s_.Ad * x_ + s_.Gu * late + s_.forcing[static_cast<std::size_t>(k_ & (kForceRing - 1))];
    ++k_;
  }

  // False once either side leaves the deployment's divergence limits (NaN included).
  bool plausible(const tether::model::ControllerStep& out) const {
    return x_.cwiseAbs().maxCoeff() <= s_.max_state &&
           out.u.cwiseAbs().maxCoeff() <= s_.max_command;
  }

  long k() const { return k_; }

 private:
  const Setup& s_;
  AdaptivePredictiveController ctl_;
  double delay_s_;
  double period_s_;
  std::vector<Vec2> line_;
  Vec6 x_ = Vec6::Zero();
  long k_ = 0;
};

double percentile_us(std::vector<std::int64_t>& ns, double fraction) {
  if (ns.empty()) return 0.0;
  const auto idx = static_cast<std::size_t>(fraction * static_cast<double>(ns.size() - 1));
  std::nth_element(ns.begin(), ns.begin() + static_cast<std::ptrdiff_t>(idx), ns.end());
  return static_cast<double>(ns[idx]) * 1e-3;
}

void controller_step(benchmark::State& state, PredictorKind predictor) {
  const double delay_s = static_cast<double>(state.range(0)) * 1e-3;
  const Setup* s = nullptr;
  try {
    s = &setup();
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  ControllerCoreConfig cfg = s->core;
  cfg.predictor = predictor;
  cfg.known_delay = nullptr;  // hold mode: the constant round trip is held for the future
  // Margin so m_k = t_k - d is never clamped by rounding and the ring covers the window.
  cfg.max_round_trip_s = delay_s + 0.05;

  Loop loop(*s, cfg, delay_s);
  loop.restart(0);

  // Allocated before the loop: the timed region must not touch the heap.
  std::vector<std::int64_t> ns(
      static_cast<std::size_t>(std::min(state.max_iterations, kMaxSamples)));
  std::size_t n = 0;
  std::int64_t restarts = 0;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const auto& out = loop.step();
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(out.u);
    const auto dt = std::chrono::duration_cast<std::chrono::nanoseconds>(t1 - t0);
    // Manual time: the standard figure is the step alone, without the plant or bookkeeping.
    state.SetIterationTime(std::chrono::duration<double>(dt).count());
    if (n < ns.size()) ns[n++] = dt.count();
    loop.advance(out);
    if (!loop.plausible(out)) {
      // Has not happened with the paper's gains; should it, a runaway would time a path no
      // real run takes (see the top of the file), so restart untimed and say so.
      state.PauseTiming();
      ++restarts;
      loop.restart(loop.k());
      state.ResumeTiming();
    }
  }

  ns.resize(n);
  // Max first: nth_element reorders the samples but keeps the set.
  const double max_us =
      ns.empty() ? 0.0 : static_cast<double>(*std::max_element(ns.begin(), ns.end())) * 1e-3;
  state.counters["p50_us"] = percentile_us(ns, 0.50);
  state.counters["p99_us"] = percentile_us(ns, 0.99);
  // The two-stack flips once per window, every d / Ts steps: at 20-100 ms that is 1-5% of the
  // steps and p99 is a flip step; at 1000 ms it is 0.1% and shows only at p99.9. Preemption
  // on a loaded machine lands at p99.9 too and dominates max; BM_WindowFlip gives the flip
  // alone.
  state.counters["p999_us"] = percentile_us(ns, 0.999);
  state.counters["max_us"] = max_us;
  state.counters["restarts"] = static_cast<double>(restarts);
}

void BM_ControllerStep(benchmark::State& state) {
  controller_step(state, PredictorKind::kTwoStack);
}
void BM_ControllerStepDirect(benchmark::State& state) {
  controller_step(state, PredictorKind::kDirect);
}

// 0.3 s of steps per repetition: at a 1000-step window the two-stack still flips over a hundred
// times, and twelve benchmarks x five repetitions stay well inside the suite's minute.
BENCHMARK(BM_ControllerStep)
    ->Arg(0)
    ->Arg(20)
    ->Arg(100)
    ->Arg(200)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond)
    ->UseManualTime()
    ->MinTime(0.3);
BENCHMARK(BM_ControllerStepDirect)
    ->Arg(0)
    ->Arg(20)
    ->Arg(100)
    ->Arg(200)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond)
    ->UseManualTime()
    ->MinTime(0.3);

// The two-stack's periodic extra cost on its own: the flip that rebuilds the suffix products
// of a full window of d / Ts factors. The worst two-stack step is about its p50 plus this.
// Measured apart because on a shared machine the steps' max and p99.9 are dominated by
// preemption, while the median of many flips is not. A lower bound: here the factors were
// just pushed and are in cache, in the controller they were pushed a round trip ago.
void BM_WindowFlip(benchmark::State& state) {
  namespace m = tether::model;
  const auto window = static_cast<std::size_t>(state.range(0));  // factors: d / Ts at 1 kHz
  const Setup* s = nullptr;
  try {
    s = &setup();
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  // A real factor: matrix products cost the same for any finite data, but a normal-range
  // one rules out subnormal slow paths.
  Mat6 A;
  Mat62 B;
  Vec6 b;
  m::TeleopModel(s->core.known).build(s->core.gains.theta_init, A, B, b);
  const m::Mat7 F = m::piece_transition(A, B * s->core.u_init + b, s->core.period_s);

  m::TwoStackWindowProduct product(window + 1);
  using Clock = std::chrono::steady_clock;
  long j = 0;
  for (auto _ : state) {
    // Refilled untimed: pushes land on the back stack, so the next drop must flip all of it.
    product.clear();
    for (std::size_t i = 0; i < window; ++i) product.push(j++, F);
    const auto t0 = Clock::now();
    product.drop_before(product.lo() + 1);
    const auto t1 = Clock::now();
    benchmark::DoNotOptimize(product.product());
    state.SetIterationTime(std::chrono::duration<double>(t1 - t0).count());
  }
}

BENCHMARK(BM_WindowFlip)
    ->Arg(20)
    ->Arg(100)
    ->Arg(200)
    ->Arg(500)
    ->Arg(1000)
    ->Unit(benchmark::kMicrosecond)
    ->UseManualTime()
    ->MinTime(0.1);

}  // namespace
