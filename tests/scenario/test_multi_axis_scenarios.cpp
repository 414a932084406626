// The three-axis scenarios in the lockstep simulator, against the paper's single axis: the
// box (its faces are along the axes, so the axes are truly decoupled), and the oblique wall,
// which couples x and y through its normal and so breaks the per-axis model the cores assume.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "runtime/sim/lockstep_executor.h"
#include "support/paper.h"

namespace tether {
namespace {

struct Simulated {
  runtime::SimResult result;
  std::vector<std::vector<double>> columns;  // the asked-for columns, every tick
};

Simulated simulate(const std::string& file, const std::vector<std::string>& columns,
                   const std::vector<std::string>& sets = {}) {
  const runtime::Deployment d = runtime::load_deployment(test::source_path(file), sets);
  runtime::LockstepExecutor exec(d);
  Simulated r;
  r.columns.resize(columns.size());
  r.result = exec.run([&](const runtime::RecordRow& row) {
    for (std::size_t i = 0; i < columns.size(); ++i) r.columns[i].push_back(row.get(columns[i]));
  });
  return r;
}

// What the box's first axis is compared with, bit for bit.
const std::vector<std::string> kPaperColumns = {"x_m",  "x_s",  "f_h",   "f_e",
                                                "f_cm", "f_cs", "theta5"};

// The one-axis paper run, simulated once for every test here.
const Simulated& paper_run() {
  static const Simulated r = simulate("deployment/paper.yaml", kPaperColumns);
  return r;
}
const runtime::SimResult& paper() {
  return paper_run().result;
}

TEST(ThreeAxisBox, ItsFirstAxisIsThePapersRunBitForBit) {
  // Axis 0 has the paper's intent, plant and wall (the box's x face at 0): decoupled axes and
  // one shared delay model leave it exactly the paper's, whatever the other axes do.
  std::vector<std::string> box_cols;
  box_cols.reserve(kPaperColumns.size());
  for (const std::string& c : kPaperColumns) box_cols.push_back(c + ".0");
  const Simulated& one = paper_run();
  const Simulated box = simulate("deployment/three-axis-box.yaml", box_cols);
  ASSERT_EQ(one.columns[0].size(), box.columns[0].size());
  for (std::size_t c = 0; c < kPaperColumns.size(); ++c) {
    for (std::size_t k = 0; k < one.columns[c].size(); ++k) {
      ASSERT_EQ(one.columns[c][k], box.columns[c][k]) << kPaperColumns[c] << " at tick " << k;
    }
  }
}

TEST(ThreeAxisBox, EveryAxisReachesItsFaceAndTracksWithinOneAndAHalfTimesThePaper) {
  const Simulated box = simulate("deployment/three-axis-box.yaml", {"f_e.0", "f_e.1", "f_e.2"});
  const runtime::SimResult& r = box.result;
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  ASSERT_EQ(r.metrics.axes.size(), 3u);
  const double bound = 1.5 * paper().metrics.xm_minus_xs.rms();
  for (std::size_t i = 0; i < 3; ++i) {
    const runtime::AxisMetrics& a = r.metrics.axes[i];
    EXPECT_LE(a.xm_minus_xs.rms(), bound) << "axis " << i;
    EXPECT_GT(a.fh_minus_fe.count(), 10000) << "axis " << i << " is in contact with its face";
    EXPECT_GT(box.columns[i].back(), 0.5) << "axis " << i << " still pushes at the end";
  }
  // The corner: every face pushes at once for the last 14 s (z, the last, settles on its face
  // by 25.4 s in this run: a second after it reaches it, at 24.1 s).
  for (std::size_t k = 26000; k < box.columns[0].size(); ++k) {
    ASSERT_TRUE(box.columns[0][k] > 0 && box.columns[1][k] > 0 && box.columns[2][k] > 0)
        << "tick " << k;
  }
}

TEST(ThreeAxisObliqueWall, PerAxisCoresStayBoundedButTrackItPoorly) {
  // What the mis-specified model does, so that a change to it shows: bounded, in contact, and
  // an order of magnitude worse than the paper's axis (measured: 26-31 mm RMS, 4 N force
  // error; the paper 2.2 mm, 0.03 N). z, along the wall, is untouched.
  const runtime::SimResult r = simulate("deployment/three-axis-oblique-wall.yaml", {}).result;
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  EXPECT_GT(r.metrics.fh_minus_fe.count(), 10000);
  EXPECT_LT(r.metrics.xm_minus_xs.max(), 0.5) << "bounded: the run stays under its limit";
  EXPECT_GT(r.metrics.axes[0].xm_minus_xs.rms(), 5.0 * paper().metrics.xm_minus_xs.rms());
  EXPECT_GT(r.metrics.axes[0].fh_minus_fe.rms(), 10.0 * paper().metrics.fh_minus_fe.rms());
  EXPECT_LT(r.metrics.axes[2].xm_minus_xs.rms(), 1e-4);
}

TEST(ThreeAxisObliqueWall, CoresInTheWallsFrameTrackAsThePapersAxis) {
  // With the wall's normal known, the cores run along it and across it: one meets the wall as
  // the paper's single axis does; the position error is back to the paper's.
  const runtime::SimResult r = simulate("deployment/three-axis-oblique-wall.yaml", {},
                                        {"controller.contact_normal=[1, 1, 0]"})
                                   .result;
  ASSERT_FALSE(r.diverged) << r.divergence_reason;
  const double bound = 1.5 * paper().metrics.xm_minus_xs.rms();
  EXPECT_LE(r.metrics.xm_minus_xs.rms(), bound) << "the norm over the three axes";
  EXPECT_LT(r.metrics.fh_minus_fe.rms(), 0.2);
}

}  // namespace
}  // namespace tether
