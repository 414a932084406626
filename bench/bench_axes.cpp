// Cost of the controller's step on N axes (one core per axis on the one link's round trip)
// against N single-axis controllers, each fed its own axis. The inputs are real: every
// device sample the controller held at the end of each tick of a lockstep run of the
// scenario (paper.yaml, three-axis-box.yaml, six-axis-box.yaml), captured once untimed and
// replayed. A step's cost depends on its data (the exponentials' degree follows the norm of
// the model in contact), so the reference must see the same data on each axis: the ratio
// `vs_single_axes` is the N-axis step over the sum of the single-axis steps, and
// `per_axis_us` the step over N.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <exception>
#include <memory>
#include <string>
#include <vector>

#include "controller/adaptive_mpc_params.h"
#include "controller/controller.h"
#include "runtime/config/deployment_loader.h"
#include "runtime/sim/lockstep_executor.h"

namespace {

using tether::axis_alone;
using tether::Controller;
using tether::ControllerInputs;
using tether::ControllerParams;
using tether::DeviceSample;
namespace rt = tether::runtime;

struct Capture {
  ControllerParams params;
  std::vector<DeviceSample> master, slave;  // per tick; has_command false: none yet
};

const char* scenario(long axes) {
  return axes == 1
             ? "/deployment/paper.yaml"
             : (axes == 3 ? "/deployment/three-axis-box.yaml" : "/deployment/six-axis-box.yaml");
}

Capture capture(long axes) {
  const rt::Deployment d = rt::load_deployment(std::string(TETHER_SOURCE_DIR) + scenario(axes), {});
  Capture c;
  c.params =
      rt::params_of<tether::AdaptiveMpcParams>(d, "controller").controller(d.period_s, d.axes);
  rt::LockstepExecutor exec(d);
  const auto& node = exec.graph().nodes()[exec.graph().index("controller")];
  const auto* m =
      static_cast<const tether::fw::In<DeviceSample>*>(node.setup->find_input("master"));
  const auto* s = static_cast<const tether::fw::In<DeviceSample>*>(node.setup->find_input("slave"));
  exec.run([&](const rt::RecordRow&) {
    c.master.push_back(m->newest() ? *m->newest() : DeviceSample{});
    c.slave.push_back(s->newest() ? *s->newest() : DeviceSample{});
  });
  return c;
}

const Capture& captured(long axes) {
  static std::unique_ptr<Capture> c[7];
  if (!c[axes]) c[axes] = std::make_unique<Capture>(capture(axes));
  return *c[axes];
}

// Each tick's step time [ns] over the whole capture, appended to `out`: the N-axis
// controller's, or (single) the sum of N single-axis controllers' on the axes one by one.
void time_steps(const Capture& c, bool single, std::vector<double>& out) {
  using Clock = std::chrono::steady_clock;
  const std::size_t n = c.params.axes;
  std::vector<std::unique_ptr<Controller>> ctl;
  for (std::size_t i = 0; i < (single ? n : 1); ++i) {
    ctl.push_back(std::make_unique<Controller>(single ? c.params.for_axis(i) : c.params));
  }
  DeviceSample mi, si;
  for (std::size_t k = 0; k < c.master.size(); ++k) {
    const long tick = static_cast<long>(k);
    double ns = 0.0;
    if (!single) {
      const auto t0 = Clock::now();
      benchmark::DoNotOptimize(ctl[0]->step(tick, {&c.master[k], &c.slave[k]}));
      ns = std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    }
    for (std::size_t i = 0; single && i < n; ++i) {
      mi = axis_alone(c.master[k], i);
      si = axis_alone(c.slave[k], i);
      const auto t0 = Clock::now();
      benchmark::DoNotOptimize(ctl[i]->step(tick, {&mi, &si}));
      ns += std::chrono::duration<double, std::nano>(Clock::now() - t0).count();
    }
    out.push_back(ns);
  }
}

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Medians of the per-tick times, which preemption on a shared machine barely moves (the
// means are given too, in step_mean_us).
void BM_ControllerStepAxes(benchmark::State& state) {
  const long axes = state.range(0);
  const Capture* c = nullptr;
  try {
    c = &captured(axes);
  } catch (const std::exception& e) {
    state.SkipWithError(e.what());
    return;
  }
  std::vector<double> multi, single, warm;
  time_steps(*c, false, warm);  // untimed: caches and the allocator's first pages
  for (auto _ : state) {
    // Interleaved, so that a slow moment of a shared machine falls on both.
    const std::size_t before = multi.size();
    time_steps(*c, false, multi);
    time_steps(*c, true, single);
    double run = 0.0;
    for (std::size_t i = before; i < multi.size(); ++i) run += multi[i];
    state.SetIterationTime(run * 1e-9);
  }
  double sum = 0.0;
  for (double x : multi) sum += x;
  const double p50 = median(multi), single_p50 = median(single);
  state.counters["step_p50_us"] = p50 * 1e-3;
  state.counters["step_mean_us"] = sum / static_cast<double>(multi.size()) * 1e-3;
  state.counters["per_axis_p50_us"] = p50 * 1e-3 / static_cast<double>(axes);
  state.counters["single_axes_p50_us"] = single_p50 * 1e-3;
  state.counters["vs_single_axes"] = p50 / single_p50;
}

// One 40 s scenario per iteration (40 001 steps): the whole run, contact included.
BENCHMARK(BM_ControllerStepAxes)
    ->Arg(1)
    ->Arg(3)
    ->Arg(6)
    ->Unit(benchmark::kMillisecond)
    ->UseManualTime()
    ->Iterations(5);

}  // namespace
