// A liveness watch follows the link's round trip: it allows silence up to the round trip its
// consumer knows, never less than dds.max_input_age_s nor more than dds.max_input_age_cap_s.
// Every other input keeps its fixed bound. Checked on the port layer's Safety itself, on how
// the graph resolves the bounds of the paper's deployment, on the deployment key, and end to
// end in the lockstep simulator: a muted slave is seen by the controller's watch after the
// bound its measured round trip gives, at a short and at a long round trip. Silence the
// consumer finds while catching up after it was itself held off the CPU does not count.
#include <gtest/gtest.h>
#include <spdlog/sinks/null_sink.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "common/samples.h"
#include "framework/safety.h"
#include "support/paper.h"

namespace tether {
namespace {

constexpr double kPeriod = 0.001;

std::shared_ptr<spdlog::logger> quiet() {
  return std::make_shared<spdlog::logger>("watch-bound",
                                          std::make_shared<spdlog::sinks::null_sink_mt>());
}

// One watch and one guard, both on the deployment's bound, as the graph resolves them.
class WatchBound : public ::testing::Test {
 protected:
  WatchBound() {
    inputs_.push_back(
        std::make_unique<fw::In<DeviceSample>>("alive", fw::InputPolicy::watch(), ""));
    inputs_.push_back(std::make_unique<fw::In<DeviceSample>>("law", fw::InputPolicy::guard(), ""));
  }
  fw::In<DeviceSample>& in(std::size_t i) {
    return static_cast<fw::In<DeviceSample>&>(*inputs_[i]);
  }

  // Both inputs get a sample at tick 0, then `input` (or neither) stays silent; ticks 1 to
  // `late_until` begin late (a catch-up). Returns how long the silence lasted when the
  // component went safe (ms), or -1 if it never did in 0.2 s; `age_ms` the recorded age then.
  double silent_until_safe(const std::vector<fw::AgeBound>& bounds, double round_trip,
                           std::size_t input, long late_until = 0, double* age_ms = nullptr) {
    fw::Safety safety(inputs_, bounds, kPeriod, quiet());
    for (auto& i : inputs_) i->forget();
    for (long k = 0; k <= 200; ++k) {
      const double t = static_cast<double>(k) * kPeriod;
      for (std::size_t i = 0; i < inputs_.size(); ++i) {
        in(i).begin_tick(t);
        if (k == 0 || i != input) in(i).deliver(DeviceSample{t}, fw::SampleHeader{k, false, t});
      }
      const bool on_time = k > late_until;
      if (safety.update(t, nullptr, nullptr, false, round_trip, on_time)) {
        if (age_ms) *age_ms = std::round(safety.age_s(input) * 1e3);
        return std::round(t * 1e3);
      }
    }
    return -1.0;
  }
  std::vector<std::unique_ptr<fw::InputPort>> inputs_;
};

const std::vector<fw::AgeBound> kPaperBounds = {{0.006, 0.030}, {0.006, 0.0}};

TEST_F(WatchBound, FollowsTheRoundTripBetweenTheFloorAndTheCap) {
  // Silent for one period more than the bound: the age after the tick that exceeds it.
  EXPECT_EQ(silent_until_safe(kPaperBounds, 0.0, 0), 7);      // none measured: the floor
  EXPECT_EQ(silent_until_safe(kPaperBounds, 0.003, 0), 7);    // below the floor: the floor
  EXPECT_EQ(silent_until_safe(kPaperBounds, 0.0195, 0), 20);  // followed
  EXPECT_EQ(silent_until_safe(kPaperBounds, 0.2, 0), 31);     // capped
  // What a command cannot make of it: a non-finite or negative claim is none.
  EXPECT_EQ(silent_until_safe(kPaperBounds, std::nan(""), 0), 7);
  EXPECT_EQ(silent_until_safe(kPaperBounds, -1.0, 0), 7);
  EXPECT_EQ(silent_until_safe(kPaperBounds, INFINITY, 0), 31);
}

TEST_F(WatchBound, AGuardedInputKeepsItsBoundWhateverTheRoundTrip) {
  EXPECT_EQ(silent_until_safe(kPaperBounds, 0.2, 1), 7);
}

// A consumer held off the CPU finds every input silent when it runs again; that silence
// overlaps its own absence. It counts toward staleness only from its first tick on time.
TEST_F(WatchBound, SilenceWhileTheConsumerWasLateDoesNotCount) {
  double age = 0.0;
  EXPECT_EQ(silent_until_safe(kPaperBounds, 0.0, 1, 20, &age), 27);  // 20 late, then 7 on time
  EXPECT_EQ(age, 27);  // the recorded age is the silence, all of it
  EXPECT_EQ(silent_until_safe(kPaperBounds, 0.2, 0, 40), 71);  // the watch: 40 late, then 31
  EXPECT_EQ(silent_until_safe(kPaperBounds, 0.0, 1, 0, &age), 7);
  EXPECT_EQ(age, 7);
}

TEST_F(WatchBound, ACapAtOrBelowTheFloorLeavesTheFloor) {
  EXPECT_EQ(silent_until_safe({{0.006, 0.0}, {0.006, 0.0}}, 0.2, 0), 7);
  EXPECT_EQ(silent_until_safe({{0.05, 0.03}, {0.05, 0.0}}, 0.2, 0), 51);  // the 1-hour soak's
}

TEST(WatchBoundGraph, OnlyTheWatchesOfThePaperDeploymentFollow) {
  const runtime::Deployment d = test::paper_deployment();
  const runtime::Graph g(d);
  int watches = 0;
  for (std::size_t n = 0; n < g.nodes().size(); ++n) {
    const auto& inputs = g.nodes()[n].setup->inputs();
    const std::vector<fw::AgeBound> b = g.input_max_ages(n);
    ASSERT_EQ(b.size(), inputs.size());
    for (std::size_t i = 0; i < b.size(); ++i) {
      const std::string at = g.nodes()[n].name() + "." + inputs[i]->name();
      if (inputs[i]->policy().is_watch()) {
        ++watches;
        EXPECT_EQ(b[i].base_s, 0.006) << at;
        EXPECT_EQ(b[i].follow_cap_s, 0.03) << at;
      } else {
        EXPECT_EQ(b[i].follow_cap_s, 0.0) << at;
      }
    }
  }
  // The controller's two watches on the devices, and each device's on the controller.
  EXPECT_EQ(watches, 4);
  const runtime::Deployment off = test::paper_deployment({"dds.max_input_age_cap_s=0"});
  const runtime::Graph g0(off);
  const std::size_t c = g0.index("controller");
  for (const fw::AgeBound& b : g0.input_max_ages(c)) EXPECT_EQ(b.follow_cap_s, 0.0);
}

TEST(WatchBoundGraph, TheCapIsValidatedOnLoad) {
  for (const char* bad : {"-0.01", "2", ".nan"}) {
    try {
      test::paper_deployment({std::string("dds.max_input_age_cap_s=") + bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const runtime::DeploymentError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("dds.max_input_age_cap_s"), std::string::npos) << what;
      EXPECT_NE(what.find("paper.yaml"), std::string::npos) << what;
    }
  }
}

// The paper's run with the slave muted for 0.3 s at `at`: when the controller went safe after
// the mute began, against the bound its own measured round trip gives there.
struct MuteResult {
  double detected_after_s = -1.0;
  double round_trip_s = 0.0;
};

MuteResult mute_slave_at(double at) {
  const runtime::Deployment d = test::paper_deployment({"duration_s=" + std::to_string(at + 1.0)});
  runtime::LockstepExecutor exec(d);
  exec.add_fault(runtime::ComponentFault{"slave", true, at, 0.3});
  const std::size_t ctrl = exec.graph().index("controller");
  MuteResult r;
  exec.run([&](const runtime::RecordRow& row) {
    const double t = row.get("t");
    if (t < at) r.round_trip_s = row.get("d");
    if (t >= at && r.detected_after_s < 0 && exec.safe_or_down(ctrl)) r.detected_after_s = t - at;
  });
  return r;
}

TEST(WatchBoundLockstep, AMutedSlaveIsSeenAfterTheBoundTheMeasuredRoundTripGives) {
  // The paper's round trip is 1 ms at 0.5 s (the floor decides), 15 ms at 1.77 s (followed)
  // and 0.1 s at 5 s (capped). At 1.77 s a bound that followed t - m through the silence
  // itself (m stands still when the slave does) would only trip at the cap.
  for (const double at : {0.5, 1.77, 5.0}) {
    const MuteResult r = mute_slave_at(at);
    const double bound = fw::AgeBound{0.006, 0.03}.at(r.round_trip_s);
    SCOPED_TRACE("muted at " + std::to_string(at) + " s, round trip " +
                 std::to_string(r.round_trip_s) + " s");
    ASSERT_GE(r.detected_after_s, 0.0) << "the controller never went safe";
    // The last sample came at the tick before the mute; the watch trips on the first tick its
    // age exceeds the bound. The recorded d is t - m of the tick before the mute, which can be
    // up to a period past the measurement the controller follows (m stands still between the
    // delayed samples while the delay rises).
    EXPECT_GE(r.detected_after_s, bound - kPeriod - 1e-9);
    EXPECT_LE(r.detected_after_s, bound + 2 * kPeriod + 1e-9);
  }
}

}  // namespace
}  // namespace tether
