#include "controller/adaptive_mpc_params.h"

#include <algorithm>

#include "common/param_error.h"
#include "framework/impedance.h"
#include "model/known_delay.h"

namespace tether {
namespace {
const char* const kStatedInPaper = "profile: paper states every gain";
}  // namespace

model::ControllerGains AdaptiveMpcParams::table_one() {
  model::ControllerGains g;
  g.omega = model::Vec2::Constant(-50.0);
  g.upsilon = model::Vec6::Constant(-50.0);
  g.p = model::Vec6::Constant(10.0);
  g.lambda = 10.0;
  g.gamma << 20, 20, 0.2, 60, 3.0e6, 2.0e4, 0.1;
  g.theta_min << 0, 0.5, 0.3, -20, 0, 0.5, 0.5;
  g.theta_max << 30, 30, 1.0, 20, 3000, 50, 1.0;
  g.theta_init << 6.25, 2.5, 0.625, 0, 0, 1, 1;
  g.schedule.enabled = true;
  g.sample_clock = true;
  return g;
}

void AdaptiveMpcParams::apply_profile() {
  const bool robust = profile == "robust";
  if (!constant_only_) delay_model = robust ? "measured" : "known";
  gains.schedule.enabled = robust;
  gains.sample_clock = robust;
}

void AdaptiveMpcParams::visit(fw::Visit& v) {
  v.field("profile", profile, "paper (Table I, every gain stated) or robust (the defaults)")
      .one_of({"paper", "robust"});
  if (v.reading()) apply_profile();
  const bool paper = profile == "paper";
  if (!constant_only_) {
    v.field("delay_model", delay_model,
            "known (the profile is known, the paper), measured (the round trip held) or constant")
        .one_of({"known", "measured", "constant"});
  }
  v.field("stamps", stamps, "subsample (exact m_k) or quantized (to the period)")
      .one_of({"subsample", "quantized"});
  v.field("predictor", predictor, "two_stack (O(1) window product) or direct")
      .one_of({"two_stack", "direct"});
  fw::impedance(v, "tool", tool, "the virtual tool's impedance").required(paper, kStatedInPaper);
  v.field("alpha_p", alpha_p, "", "position scaling x_m = alpha_p x_s")
      .rule(alpha_p != 0.0, "!= 0");
  v.field("alpha_f", alpha_f, "", "force scaling in the tool").rule(alpha_f != 0.0, "!= 0");
  visit_gains(v, paper);
  visit_schedule(v);
  v.field("sample_clock", gains.sample_clock,
          "identify on the sample clock (default: true with profile robust)");
  v.field("constant_delay_s", constant_delay_s, "s", "d0 of the constant-delay controller [1]")
      .required(delay_model == "constant", "delay_model: constant")
      .only_if(delay_model == "constant", "only applies to delay_model: constant")
      .non_negative();
  if (!constant_only_) {
    v.field("known_profile", known_profile,
            "the delay profile the controller assumes (default: the relay's own)")
        .only_if(delay_model == "known", "only applies to delay_model: known")
        .causal();
  }
  fw::axis_impedance(v, "master_model", master_model,
                     "the master's known dynamics, per axis (default: master:)");
  fw::axis_impedance(v, "slave_model", slave_model,
                     "the slave's known dynamics, per axis (default: slave:)");
  v.field("initial_command", initial_command, 0, "N",
          "[f_cs, f_cm] assumed in force before the first step, or such a pair per axis in "
          "turn (default: a plant equilibrium)")
      .rule(initial_command.size() >= 2 && initial_command.size() % 2 == 0,
            "[f_cs, f_cm], or a pair per axis");
  v.field("contact_normal", contact_normal, 0, "",
          "more axes than one: run the cores in a frame whose first axis is this normal (a "
          "known wall's), so the wall meets one core (needs the same device model on every "
          "axis)");
  v.field("max_round_trip_s", max_round_trip_s, "s",
          "the longest round trip commands are kept in flight for (default: the relay's + 50 ms)")
      .positive();
  v.field("record_inputs", record_inputs,
          "record each step's inputs, and its command and estimates, exactly (for a replay)");
}

void AdaptiveMpcParams::visit_gains(fw::Visit& v, bool paper) {
  model::ControllerGains& g = gains;
  v.vector("omega", g.omega, "", "diag of Omega (34)").required(paper, kStatedInPaper).negative();
  v.vector("upsilon", g.upsilon, "", "diag of Upsilon (37)")
      .required(paper, kStatedInPaper)
      .negative();
  v.vector("p", g.p, "", "diag of P (43)").required(paper, kStatedInPaper).positive();
  v.field("lambda", g.lambda, "1/s", "output gain lambda (27)-(28)")
      .required(paper, kStatedInPaper)
      .positive();
  v.vector("gamma", g.gamma, "", "diag of Gamma (45)")
      .required(paper, kStatedInPaper)
      .non_negative();
  v.vector("theta_min", g.theta_min, "",
           "lower bounds of theta (K1/M1 D1/M1 1/M1 fh*/M1 K2/M2 "
           "D2/M2 1/M2)")
      .required(paper, kStatedInPaper);
  v.vector("theta_max", g.theta_max, "", "upper bounds of theta").required(paper, kStatedInPaper);
  v.vector("theta_init", g.theta_init, "", "initial estimate of theta")
      .required(paper, kStatedInPaper);
}

void AdaptiveMpcParams::visit_schedule(fw::Visit& v) {
  model::DelaySchedule& sc = gains.schedule;
  v.raw().group(
      {"schedule", "", "gains scheduled on the measured round trip"},
      [&sc](fw::ParamVisitor& inner) {
        fw::Visit s(inner);
        // A schedule section means a schedule, whatever the profile's default.
        if (s.present()) sc.enabled = true;
        s.field("enabled", sc.enabled,
                "on (default: true with profile robust or a schedule: section)");
        s.field("lambda_delay_product", sc.lambda_delay_product, "s", "c: lambda d <= c")
            .positive();
        s.field("lambda_min", sc.lambda_min, "1/s", "lower end of lambda").positive();
        s.field("lambda_rate", sc.lambda_rate, "1/s^2", "|d lambda/dt| at most").positive();
        s.field("release_s", sc.release_s, "s", "how slowly d forgets a spike").positive();
        s.field("rate_weight", sc.rate_weight, "", "weight of |dd/dt| in d_e").non_negative();
        s.field("rate_filter_s", sc.rate_filter_s, "s", "low-pass of |dd/dt|").positive();
        s.field("scale_omega", sc.scale_omega, "scale Omega with lambda");
        s.field("omega_min_ratio", sc.omega_min_ratio, "", "Omega never below this ratio")
            .rule(sc.omega_min_ratio > 0.0 && sc.omega_min_ratio <= 1.0, "in (0, 1]");
      });
}

ControllerParams AdaptiveMpcParams::controller(double period_s, std::size_t axes) const {
  ControllerParams c;
  c.period_s = period_s;
  c.axes = axes;
  master_model.require_axes(axes, "master_model");
  slave_model.require_axes(axes, "slave_model");
  const std::size_t pairs = initial_command.size() / 2;
  require(pairs == 1 || pairs == axes, "initial_command", initial_command.size(),
          "needs [f_cs, f_cm] or a pair per axis (axes: " + std::to_string(axes) + ")");
  for (std::size_t i = 1; i < axes; ++i) {  // axis 0's: known and u_init, below
    c.master_axis[i] = master_model.axis(i);
    c.slave_axis[i] = slave_model.axis(i);
    const std::size_t p = pairs == 1 ? 0 : 2 * i;
    c.u_init_axis[i] << initial_command[p], initial_command[p + 1];
  }
  c.contact_normal = contact_normal;
  c.known.master = master_model.axis(0);
  c.known.slave = slave_model.axis(0);
  c.known.tool = tool;
  c.known.alpha_p = alpha_p;
  c.known.alpha_f = alpha_f;
  c.gains = gains;
  c.predictor =
      predictor == "two_stack" ? model::PredictorKind::kTwoStack : model::PredictorKind::kDirect;
  c.max_round_trip_s = max_round_trip_s;
  c.delay_model = delay_model == "known"      ? DelayModelKind::kKnown
                  : delay_model == "measured" ? DelayModelKind::kMeasured
                                              : DelayModelKind::kConstant;
  c.stamps = stamps == "subsample" ? model::StampResolution::kSubSample
                                   : model::StampResolution::kQuantized;
  c.constant_delay_s = constant_delay_s;
  c.u_init << initial_command[0], initial_command[1];
  if (c.delay_model == DelayModelKind::kKnown && !known_profile.relay) {
    c.known_delay = std::make_shared<model::KnownDelay>(known_profile.tau1, known_profile.tau2);
  }
  return c;
}

void AdaptiveMpcParams::validate() const {
  if (delay_model == "known" && known_profile.relay) {
    throw ParamError("known_profile",
                     "delay_model known needs the profile it assumes (the "
                     "six-section form takes the relay's; give known_profile)");
  }
  // The axis count is the deployment's, checked when the component is built; here the lists
  // only need to agree with one another.
  const std::size_t axes = std::max({initial_command.size() / 2, contact_normal.size(),
                                     master_model.longest(), slave_model.longest()});
  controller(1e-3, std::min(axes, kMaxAxes)).validate();
}

}  // namespace tether
