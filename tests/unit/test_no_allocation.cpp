// The 1 kHz path allocates nothing: a counting global operator new in this binary only.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "controller/controller.h"
#include "runtime/monitor/monitor_store.h"
#include "runtime/sim/lockstep_executor.h"
#include "support/moving_plant.h"
#include "support/paper.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}

namespace tether {
namespace {

TEST(NoAllocation, ControllerStepNeverAllocates) {
  const runtime::Deployment d = test::paper_deployment();
  Controller controller(test::controller_params(d));
  DeviceSample master, slave;
  long allocations_in_step = 0;
  for (long k = 0; k < 3000; ++k) {
    const double t = static_cast<double>(k) * 1e-3;
    test::moving_plant(t, 1, master, slave);
    const long before = g_allocations.load();
    const ControllerOutput out = controller.step(k, {&master, &slave});
    allocations_in_step += g_allocations.load() - before;
    ASSERT_TRUE(std::isfinite(out.command.f_cm[0]));
  }
  EXPECT_EQ(allocations_in_step, 0);
  EXPECT_TRUE(controller.core().started());
}

// Runs a deployment for 25 s; the counter may move only while setting up (before 1 s).
void expect_steady_state_allocates_nothing(const runtime::Deployment& d) {
  long at_1s = -1, at_25s = -1;
  runtime::LockstepExecutor exec(d);
  exec.run([&](const runtime::RecordRow& r) {
    if (std::abs(r.get("t") - 1.0) < 1e-9) at_1s = g_allocations.load();
    if (std::abs(r.get("t") - 25.0) < 1e-9) at_25s = g_allocations.load();
  });
  ASSERT_GE(at_1s, 0);
  ASSERT_GE(at_25s, 0);
  EXPECT_EQ(at_25s, at_1s);
}

TEST(NoAllocation, WholeLockstepTickAllocatesNothingInSteadyState) {
  // Devices, relay and controller together.
  expect_steady_state_allocates_nothing(test::paper_deployment({"duration_s=25"}));
}

TEST(NoAllocation, RobustProfileOnARealTraceAllocatesNothingInSteadyState) {
  // The schedule, the sample clock and the tool's catch-up steps after a stall, together.
  expect_steady_state_allocates_nothing(runtime::load_deployment(
      test::source_path("deployment/trace-fibre-repeater.yaml"), {"duration_s=25"}));
}

// What the monitor's DDS listeners do for every 1 kHz sample, beyond the first fill.
TEST(NoAllocation, MonitorPushNeverAllocates) {
  monitor::RunMeta meta;
  meta.components = {"operator", "master", "slave"};
  monitor::MonitorStore store(meta, 2.0);  // small rings: the test wraps them
  float row[15] = {};
  const long before = g_allocations.load();
  for (long k = 0; k < 10000; ++k) {
    row[0] = static_cast<float>(k);
    store.push(monitor::Stream::kTelemetry, static_cast<double>(k) * 1e-3, row);
    store.push(monitor::Stream::kSlave, static_cast<double>(k) * 1e-3, row);
    store.heard(2, k);
    store.set_alive(2, 1, false);
  }
  EXPECT_EQ(g_allocations.load() - before, 0);
  EXPECT_EQ(store.pushed(monitor::Stream::kTelemetry), 10000u);
}

TEST(NoAllocation, CounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* p = new std::vector<int>(10);
  delete p;
  EXPECT_GE(g_allocations.load() - before, 2);
}

}  // namespace
}  // namespace tether
