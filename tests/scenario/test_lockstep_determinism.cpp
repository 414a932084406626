#include <gtest/gtest.h>

#include <array>
#include <cstring>
#include <vector>

#include "runtime/lockstep_executor.h"
#include "support/paper.h"

namespace tether {
namespace {

std::vector<runtime::RecordRow> record(const runtime::Deployment& d) {
  std::vector<runtime::RecordRow> rows;
  runtime::LockstepExecutor exec(d);
  exec.run([&](const runtime::RecordRow& r) { rows.push_back(r); });
  return rows;
}

// The signals compared: physical state, commands, and the controller's inner state.
std::array<double, 14> fields(const runtime::RecordRow& r) {
  return {r.t,
          r.master.x,
          r.master.v,
          r.master.force,
          r.slave.x,
          r.slave.v,
          r.slave.force,
          r.xt,
          r.command.f_cm,
          r.command.f_cs,
          r.telemetry.m,
          r.telemetry.q,
          r.telemetry.theta(4),
          r.telemetry.y(0)};
}

bool bit_identical(const runtime::RecordRow& a, const runtime::RecordRow& b) {
  const auto va = fields(a);
  const auto vb = fields(b);
  return std::memcmp(va.data(), vb.data(), sizeof va) == 0;
}

TEST(LockstepExecutor, SameDeploymentGivesBitIdenticalRecordings) {
  // Through contact (20.1 s), so the adaptation of K2/M2 is exercised too.
  const runtime::Deployment d = test::paper_deployment({"duration_s=22"});
  const auto first = record(d);
  const auto second = record(d);
  ASSERT_EQ(first.size(), second.size());
  ASSERT_EQ(first.size(), 22001u);
  for (std::size_t i = 0; i < first.size(); ++i) {
    ASSERT_TRUE(bit_identical(first[i], second[i])) << "rows differ at t = " << first[i].t;
  }
}

TEST(LockstepExecutor, AChangedGainChangesTheRecording) {
  // The determinism check above must be able to fail: a tiny change shows up.
  const auto a = record(test::paper_deployment({"duration_s=2"}));
  const auto b = record(test::paper_deployment({"duration_s=2", "controller.lambda=10.000001"}));
  ASSERT_EQ(a.size(), b.size());
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i) differs = differs || !bit_identical(a[i], b[i]);
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace tether
