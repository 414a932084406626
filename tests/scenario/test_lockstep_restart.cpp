// Kill and restart of each component in the lockstep simulator (issue: a restarted device
// must not teleport). A killed instance neither steps nor sends for the outage, a relay loses
// what it held; at the outage's end it is built afresh and resumes from what it last
// recorded, as the distributed host does from its table. Checked, for each of the six
// components, in free motion and in contact at d = 0.2 s, under both controller profiles:
// - identical to the uninterrupted run up to the kill (the fault changes nothing before it);
// - a restarted device's first state is its last recorded one advanced across the outage by
//   the outage's physics, integrated here independently (the master: no rendered force, the
//   hand pushing with its intent; the slave: its hold against the wall);
// - a device that kept running moved continuously (no step larger than its speed allows);
// - bounded, and every component out of safe mode within 2 s of the outage's end. The soak's
//   bound for a kill is 15 s, for the process to start and be discovered; here the restart is
//   immediate, so the tighter bound of its other faults applies;
// - tracking within the soak's bound once the restart's transient has settled;
// - under the robust profile, the schedule's λ·d ≤ c from the outage's end: every start
//   takes the schedule's target, so a restart at d = 0.2 s does not begin at λ_max.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "controller/adaptive_mpc_params.h"
#include "environment/environment.h"
#include "model/device_dynamics.h"
#include "support/paper.h"

namespace tether {
namespace {

struct Trace {
  std::vector<double> t, xm, vm, xs, vs;
  std::vector<double> lambda_d;  // λ d of the adaptive MPC's step, 0 when it is not active
  std::vector<bool> any_safe;
  runtime::SimResult result;
};

Trace run(const runtime::Deployment& d, const std::vector<runtime::ComponentFault>& faults) {
  runtime::LockstepExecutor exec(d);
  for (const auto& f : faults) exec.add_fault(f);
  Trace tr;
  const std::size_t nodes = exec.graph().nodes().size();
  const std::size_t ctrl = exec.graph().index("controller");
  tr.result = exec.run([&](const runtime::RecordRow& r) {
    // The controller's own signals, looked up each row: a restart builds a new component.
    const fw::Setup* setup = exec.graph().nodes()[ctrl].setup.get();
    double lambda = 0.0;
    for (const fw::SignalInfo& s : setup->signals()) {
      if (s.name == "lambda") lambda = *s.value;
    }
    tr.lambda_d.push_back(r.get("active") > 0.5 ? lambda * r.get("d") : 0.0);
    tr.t.push_back(r.get("t"));
    tr.xm.push_back(r.get("x_m"));
    tr.vm.push_back(r.get("v_m"));
    tr.xs.push_back(r.get("x_s"));
    tr.vs.push_back(r.get("v_s"));
    bool safe = false;
    for (std::size_t n = 0; n < nodes; ++n) safe = safe || exec.safe_or_down(n);
    tr.any_safe.push_back(safe);
  });
  return tr;
}

// The paper's plant with its delay phase shifted by pi and the contact scenario's intent:
// contact begins near t = 20.1 s, where the round trip is at its 0.2 s maximum.
const std::vector<std::string> kContactAtMaxDelay = {
    "relay.round_trip.cosine.phase=3.141592653589793",
    "operator.intent=[[0,-0.3],[1,-0.3],[4,-0.06],[7,-0.3],[10,-0.06],[13,-0.3],[15,-0.3],"
    "[19,-0.03],[21,0.3],[23,2],[26,2],[28,4],[31,4],[33,1.5],[40,1.5]]"};

struct Case {
  const char* component;
  bool contact;
  bool robust;
};

std::string name_of(const ::testing::TestParamInfo<Case>& i) {
  return std::string(i.param.component) + (i.param.contact ? "_InContact" : "_InFreeMotion") +
         (i.param.robust ? "_Robust" : "_Paper");
}

constexpr double kOutage = 0.3;  // s: a kill and a restart, as the soak's take 0.2-2 s
constexpr double kRecoverWithin = 2.0;
// A restart in contact at d = 0.2 s leaves a transient of a few cm: the hand pushed the master
// on through the outage, and its intent then ramps from 0.3 to 2 N. How large that transient
// is over a fixed window is a matter of its phase: with safe mode beginning 6, 10, 20, 30 or
// 50 ms after the kill, the RMS over the two seconds after kRecoverWithin moved between 3 and
// 29 mm (measured on the slave's and the master's robust cases) with the same trajectory
// shape. Tracking is therefore judged once it has settled, from here after the outage's end
// (every case then tracks within 16 mm RMS, and none is worse than 0.11 m at any moment, for
// any of those detection times).
constexpr double kSettledAfter = 3.0;
constexpr double kSettledFor = 2.0;

class LockstepRestart : public ::testing::TestWithParam<Case> {
 protected:
  void SetUp() override {
    const Case& c = GetParam();
    // Free motion: 5 s, the hand pulling back. Contact: from 20.5 s, where d = 0.2 s; the
    // paper's gains chatter on the wall at that delay, so the first tick pressing into it.
    at_ = c.contact ? 20.5 : 5.0;
    std::vector<std::string> sets = c.contact ? kContactAtMaxDelay : std::vector<std::string>{};
    sets.push_back("duration_s=" + std::to_string(at_ + kOutage + kSettledAfter + kSettledFor));
    if (c.robust) sets.push_back("controller.profile=robust");
    d_ = test::paper_deployment(sets);
  }
  // The first recorded row at or after t.
  static std::size_t row_at(const Trace& tr, double t) {
    return static_cast<std::size_t>(std::lower_bound(tr.t.begin(), tr.t.end(), t - 1e-9) -
                                    tr.t.begin());
  }
  runtime::Deployment d_;
  double at_ = 0.0;
};

TEST_P(LockstepRestart, ResumesWhereTheOutagesPhysicsTookItAndRecovers) {
  const Case& c = GetParam();
  const Trace clean = run(d_, {});
  if (c.contact) {
    std::size_t i = row_at(clean, at_);
    while (i < clean.t.size() && clean.xs[i] < 5e-4) ++i;  // 0.5 N into the wall
    ASSERT_LT(i, clean.t.size());
    at_ = clean.t[i];
    ASSERT_LT(at_, 21.0) << "no contact near the delay's maximum";
  }
  const Trace hit = run(d_, {{c.component, false, at_, kOutage}});
  ASSERT_FALSE(clean.result.diverged);
  EXPECT_FALSE(hit.result.diverged) << "at " << hit.result.diverged_at_s.value_or(-1.0);
  ASSERT_GT(hit.t.size(), 1000u);

  // Nothing changes before the kill.
  const std::size_t k_kill = row_at(hit, at_);
  ASSERT_EQ(hit.t[k_kill - 1], clean.t[k_kill - 1]);
  for (std::size_t i = 0; i < k_kill; ++i) {
    ASSERT_EQ(hit.xm[i], clean.xm[i]) << "t = " << hit.t[i];
    ASSERT_EQ(hit.xs[i], clean.xs[i]) << "t = " << hit.t[i];
  }

  // Rows go missing while a recorded component is down; find the gap, if any.
  std::size_t gap = 0;
  for (std::size_t i = 1; i < hit.t.size(); ++i) {
    if (hit.t[i] - hit.t[i - 1] > 1.5 * d_.period_s) gap = i;
  }
  const std::string who = c.component;
  const bool device = who == "master" || who == "slave";
  if (device) {
    ASSERT_GT(gap, 0u) << "a dead device records nothing: the rows of its outage are missing";
    const double span = hit.t[gap] - hit.t[gap - 1];
    EXPECT_NEAR(span, kOutage + d_.period_s, 1.5 * d_.period_s);
    const auto& dev = test::device_params(d_, who);
    model::AxisState s = who == "master" ? model::AxisState{hit.xm[gap - 1], hit.vm[gap - 1]}
                                         : model::AxisState{hit.xs[gap - 1], hit.vs[gap - 1]};
    const long n = std::lround(span / dev.substep_s);
    if (who == "master") {
      // No rendered force; the hand's intent as the restarted master first hears it (the
      // operator steps later in the tick: its sample of the tick before), held across.
      const model::MasterArmDynamics dyn{dev.axis(0), test::operator_params(d_).arm(0)};
      const double fh =
          Operator(test::operator_params(d_), 1).step(hit.t[gap] - d_.period_s).fh_star[0];
      const auto acc = [&](double, const model::AxisState& a) {
        return dyn.acceleration(a, 0.0, fh);
      };
      for (long i = 0; i < n; ++i) s = model::rk4_step(s, 0.0, dev.substep_s, acc);
      EXPECT_NEAR(hit.xm[gap], s.x, 1e-9) << "from x = " << hit.xm[gap - 1];
      EXPECT_NEAR(hit.vm[gap], s.v, 1e-9);
    } else {
      // The hold where it was, against the wall's law: f_e = max(0, k x + b v) for x > 0.
      const auto& env = runtime::params_of<EnvironmentParams>(d_, "environment");
      const model::Impedance z = dev.axis(0);
      const double x0 = s.x;
      const auto acc = [&](double, const model::AxisState& a) {
        const double fe = a.x > 0.0 ? std::max(0.0, env.stiffness * a.x + env.damping * a.v) : 0.0;
        const double hold = -dev.hold_stiffness * (a.x - x0) - dev.hold_damping * a.v;
        return (hold - fe - z.damping * a.v - z.stiffness * a.x) / z.mass;
      };
      for (long i = 0; i < n; ++i) s = model::rk4_step(s, 0.0, dev.substep_s, acc);
      EXPECT_NEAR(hit.xs[gap], s.x, 1e-9) << "from x = " << hit.xs[gap - 1];
      EXPECT_NEAR(hit.vs[gap], s.v, 1e-9);
    }
  }
  // Every step of a device that was running is within what its speed allows (no teleport),
  // across the gap too when the device itself was not the one down.
  for (std::size_t i = 1; i < hit.t.size(); ++i) {
    const double dt = hit.t[i] - hit.t[i - 1];
    if (i == gap && device) continue;  // checked against the outage's physics above
    const double vm = std::max(std::abs(hit.vm[i]), std::abs(hit.vm[i - 1]));
    const double vs = std::max(std::abs(hit.vs[i]), std::abs(hit.vs[i - 1]));
    if (dt > 1.5 * d_.period_s) continue;  // a controller's outage: the devices' own rows only
    ASSERT_LE(std::abs(hit.xm[i] - hit.xm[i - 1]), 1.5 * vm * dt + 1e-7) << "t = " << hit.t[i];
    ASSERT_LE(std::abs(hit.xs[i] - hit.xs[i - 1]), 1.5 * vs * dt + 1e-7) << "t = " << hit.t[i];
  }
  // Out of safe mode by itself, and staying out, within the bound after the outage's end.
  const double end = at_ + kOutage;
  double last_safe = -1.0;
  for (std::size_t i = 0; i < hit.t.size(); ++i) {
    if (hit.any_safe[i]) last_safe = hit.t[i];
  }
  EXPECT_LE(last_safe, end + kRecoverWithin) << "still or again in safe mode";
  // Tracking, once settled (kSettledAfter): within the soak's bounds for its hour, or, where
  // the uninterrupted run itself tracks worse there (the paper's gains chatter on the wall at
  // d = 0.2 s), no worse than it by more than a quarter. The worst error from the recovery on
  // stays within the soak's bound for it.
  const auto rms_from = [&](const Trace& tr, double from) {
    double sq = 0.0;
    std::size_t m = 0;
    for (std::size_t i = row_at(tr, from); i < tr.t.size(); ++i, ++m) {
      const double e = tr.xm[i] - tr.xs[i];
      sq += e * e;
    }
    EXPECT_GT(m, 500u);
    return std::sqrt(sq / static_cast<double>(std::max<std::size_t>(m, 1)));
  };
  const double rms = rms_from(hit, end + kSettledAfter);
  const double clean_rms = rms_from(clean, end + kSettledAfter);
  EXPECT_LE(rms, std::max(0.02, 1.25 * clean_rms)) << "uninterrupted: " << clean_rms;
  double worst = 0.0;
  for (std::size_t i = row_at(hit, end); i < hit.t.size(); ++i) {
    worst = std::max(worst, std::abs(hit.xm[i] - hit.xs[i]));
  }
  EXPECT_LE(worst, 0.5);
  if (c.robust) {
    // The schedule's bound on the loop's delay phase, λ d ≤ c, holds from the outage's end
    // (a restart's first step included) as in the uninterrupted run: a restart starts at the
    // target, not at λ_max. During the outage itself a held m lets d grow faster than λ may
    // fall; the controller's inputs are stale then and safe mode decides.
    const double cap =
        runtime::params_of<AdaptiveMpcParams>(d_, "controller").gains.schedule.lambda_delay_product;
    const auto max_after = [&](const Trace& tr) {
      double v = 0.0;
      for (std::size_t i = row_at(tr, end); i < tr.t.size(); ++i) v = std::max(v, tr.lambda_d[i]);
      return v;
    };
    EXPECT_LE(max_after(hit), cap * (1.0 + 1e-12)) << "uninterrupted: " << max_after(clean);
  }
}

std::vector<Case> cases() {
  std::vector<Case> v;
  for (const char* c : {"operator", "master", "slave", "environment", "controller", "relay"}) {
    for (bool contact : {false, true}) {
      for (bool robust : {false, true}) v.push_back({c, contact, robust});
    }
  }
  return v;
}

INSTANTIATE_TEST_SUITE_P(EachComponent, LockstepRestart, ::testing::ValuesIn(cases()), name_of);

TEST(LockstepFaults, AnInstanceTheGraphDoesNotHaveIsRefusedByName) {
  const runtime::Deployment d = test::paper_deployment({"duration_s=1"});
  runtime::LockstepExecutor exec(d);
  try {
    exec.add_fault({"slav", false, 0.5, 0.1});
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("'slav' is not a component"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace tether

namespace tether {
namespace {

// The one-hour soak's kill -9 of the master at 1085 s, in lockstep: the intent repeats every
// 40 s and the round trip every 20 s, so 45 s is the same phase of both. The restarted master
// joined 2.2 s later, with the round trip near its 0.2 s maximum and the hand 3 cm from the
// held slave.
TEST(LockstepRestartSoak, TheSoaksMasterKillRecoversAndStaysBounded) {
  const runtime::Deployment d = runtime::load_deployment(
      test::source_path("deployment/soak.yaml"), {"duration_s=60", "dds.max_input_age_s=0.05"});
  runtime::LockstepExecutor exec(d);
  exec.add_fault({"master", false, 45.0, 2.2});
  double worst = 0.0;
  const runtime::SimResult res = exec.run([&](const runtime::RecordRow& r) {
    if (r.get("t") > 47.2) worst = std::max(worst, std::abs(r.get("x_m") - r.get("x_s")));
  });
  EXPECT_FALSE(res.diverged) << "at " << res.diverged_at_s.value_or(-1.0);
  EXPECT_LE(worst, 0.5);
}

}  // namespace
}  // namespace tether
