// controller/adaptive-mpc: the paper's adaptive model-predictive controller as a component,
// and controller/constant-delay, the same with the constant-delay model of its ref. [1].
//
// Safe mode (the port layer's verdict): a short episode (a stalled producer) keeps the core
// running on held inputs, as through any gap; a long one (a device died) freezes it, since
// the commands in flight stop meaning anything, and on recovery it restarts from the new
// measurements, keeping what it learnt. While safe, its commands carry no force.
#include "common/axis_signals.h"
#include "common/param_error.h"
#include "controller/adaptive_mpc_params.h"
#include "controller/controller.h"
#include "controller/recorded_inputs.h"
#include "framework/registry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace tether {
namespace {

// Safe-mode episodes longer than this restart the controller core on recovery.
constexpr double kRestartAfter_s = 0.05;

class AdaptiveMpcComponent : public fw::Component {
 public:
  using Params = AdaptiveMpcParams;
  AdaptiveMpcComponent(const AdaptiveMpcParams& p, fw::Setup& s)
      : controller_(p.controller(s.period_s(), s.axes())),
        master_(s.input<DeviceSample>("master", kMeasurement, "the master's state, delayed")),
        slave_(s.input<DeviceSample>("slave", kMeasurement, "the slave's state, delayed")),
        master_alive_(s.input<DeviceSample>("master_alive", fw::InputPolicy::watch(),
                                            "the master's own state: is it alive (optional)")
                          .optional()),
        slave_alive_(s.input<DeviceSample>("slave_alive", fw::InputPolicy::watch(),
                                           "the slave's own state: is it alive (optional)")
                         .optional()),
        command_(s.output<CommandSample>("command", "f_cs and f_cm, stamped and numbered")),
        record_inputs_(p.record_inputs) {
    s.phase(0.5);
    if (record_inputs_ && s.axes() > 1) {
      throw ParamError("record_inputs", "records one axis only (the deployment has axes: " +
                                            std::to_string(s.axes()) + ")");
    }
    declare_signals(s);
    if (record_inputs_) inputs_.declare(s);
  }

  void step(const fw::Tick& tick) override {
    if (tick.safe && tick.safe_for_s >= kRestartAfter_s && !frozen_) {
      frozen_ = true;
      frozen_since_ = tick.t - tick.safe_for_s;
    }
    double suspended_since = std::numeric_limits<double>::quiet_NaN();
    if (!tick.safe && was_safe_ && frozen_) {
      controller_.suspend(frozen_since_);
      suspended_since = frozen_since_;
      frozen_ = false;
    }
    was_safe_ = tick.safe;
    CommandSample cmd;
    cmd.seq = static_cast<std::uint64_t>(tick.k);
    cmd.sent_at = tick.t;
    ControllerTelemetry tm;
    if (!frozen_) {
      // A device that reports holding (its own safe mode) refuses commands just as it does in
      // the controller's safe mode: identification pauses until its echo says otherwise.
      const bool holding = (master_.has_data() && master_.newest_header().safe) ||
                           (slave_.has_data() && slave_.newest_header().safe);
      const ControllerInputs in{master_.newest(), slave_.newest(), tick.safe || holding};
      if (record_inputs_)
        inputs_.capture(in.master, in.slave, in.commands_refused, false, suspended_since);
      const ControllerOutput out = controller_.step(tick.k, in);
      cmd = out.command;
      tm = out.telemetry;
      last_ = tm;
    } else {
      tm = last_;
      tm.active = false;
      tm.identifying = false;
      if (record_inputs_) inputs_.capture(nullptr, nullptr, true, true, suspended_since);
    }
    if (tick.safe) {  // devices in safe mode ignore them anyway
      cmd.f_cm.fill(0.0);
      cmd.f_cs.fill(0.0);
    }
    // The round trip of the newest measurement. Between measurements t - m grows by a period
    // a period: followed, a dead slave's silence would raise its own watch's bound to the cap.
    if (tm.active && tm.sample_stamp > rt_stamp_) {
      rt_stamp_ = tm.sample_stamp;
      round_trip_ = tm.d;
    }
    cmd.round_trip = round_trip_;  // the devices' watches on the controller follow it
    command_.write(cmd);
    record(cmd, tm);
  }

  // A restarted controller keeps what its predecessor learnt: θ̂ from its last row. Starting
  // again from θ̂_init (1/M2 at twice the slave's) made the loop oscillate at a 0.2 s round
  // trip and diverge 4.8 s after a kill in the one-hour soak.
  void resume(const fw::RecordedState& last) override {
    const std::size_t n = controller_.axes();
    std::array<model::Theta, kMaxAxes> theta;
    for (std::size_t a = 0; a < n; ++a) {
      for (int i = 0; i < 7; ++i) {
        const double v = last.at(axis_name("theta" + std::to_string(i + 1), a, n), std::nan(""));
        if (!std::isfinite(v)) return;  // nothing usable recorded: start afresh
        theta[a](i) = v;
      }
    }
    controller_.resume(theta.data(), last.t);
  }

  // What the newest measurement gave (held through a gap and a freeze): its watches on the
  // devices follow it.
  double link_round_trip_s() const override { return round_trip_; }

  fw::Counters counters() const override {
    const auto& rt = controller_.round_trip().counters();
    return {{"measurement_held", rt.held},
            {"stamp_non_monotonic", rt.non_monotonic},
            {"stamp_from_future", rt.from_future},
            {"singular_input_holds", held_count()}};
  }
  fw::Diagnostics diagnose() const override {
    double drift = 0.0, excess = 0.0;  // the worst axis'
    for (std::size_t i = 0; i < controller_.axes(); ++i) {
      drift = std::max(drift, controller_.core(i).window_product_drift());
      excess = std::max(excess, controller_.core(i).theta_bound_excess());
    }
    return {{"window_product_drift", drift}, {"theta_bound_excess", excess}};
  }

 private:
  std::uint64_t held_count() const {
    std::uint64_t n = 0;
    for (std::size_t i = 0; i < controller_.axes(); ++i) n += controller_.core(i).held_count();
    return n;
  }
  // Delayed measurements: stale ones (beyond what the channel's delay explains) put the
  // controller in safe mode; a device in safe mode does not (the controller pauses
  // identification instead, see step()).
  static constexpr fw::InputPolicy kMeasurement = fw::InputPolicy::measurement();

  void declare_signals(fw::Setup& s) {
    using fw::SignalFormat;
    using fw::SignalLimit;
    // What a replay compares is written exactly when the inputs are recorded.
    const SignalFormat out = record_inputs_ ? SignalFormat::kExact : SignalFormat::kReal;
    const std::size_t n = s.axes();
    s.signal("active", "", "1 once both devices echo a command and the core runs", &active_,
             SignalFormat::kFlag);
    axis_signals(s, "f_cs", "N", "command to the slave", f_cs_.data(), out, SignalLimit::kCommand);
    axis_signals(s, "f_cm", "N", "command to the master", f_cm_.data(), out, SignalLimit::kCommand);
    s.signal("d", "s", "measured round trip t - m", &tm_.d);
    s.signal("m", "s", "m_k used by the controller", &tm_.m);
    s.signal("q", "s", "q(t_k): the end of the prediction horizon", &tm_.q);
    s.signal("dq_dt", "", "dq/dt", &tm_.qdot);
    s.signal("dd_dt", "", "measured rate of the round trip", &tm_.dd_dt);
    s.signal("delay_margin", "", "1 - dd/dt, which the paper needs > 0 (16)", &tm_.margin);
    s.signal("delay_model_error", "s", "measured m - the delay model's prediction of it",
             &tm_.model_error);
    static const char* const kTheta[7] = {"K1/M1", "D1/M1", "1/M1", "fh*/M1",
                                          "K2/M2", "D2/M2", "1/M2"};
    static const char* const kThetaUnit[7] = {"1/s^2", "1/s", "1/kg", "N/kg",
                                              "1/s^2", "1/s", "1/kg"};
    // Each core's, as its last step left it (a frozen core's too), read in place: the cores
    // live behind unique_ptrs that never move.
    const auto at = [this](std::size_t a) -> const AxisTelemetry& {
      return controller_.axis_telemetry(a);
    };
    for (int i = 0; i < 7; ++i) {
      for (std::size_t a = 0; a < n; ++a) {
        s.signal(axis_name("theta" + std::to_string(i + 1), a, n), kThetaUnit[i],
                 std::string("estimate of ") + kTheta[i] + axis_doc(a, n), at(a).theta.data() + i,
                 out);
      }
    }
    for (std::size_t a = 0; a < n; ++a)
      s.signal(axis_name("y1", a, n), "", "output y1 (27)" + axis_doc(a, n), at(a).y.data());
    for (std::size_t a = 0; a < n; ++a)
      s.signal(axis_name("y2", a, n), "", "output y2 (28)" + axis_doc(a, n), at(a).y.data() + 1);
    s.signal("sample_stamp", "s", "when the slave sample behind m was taken", &tm_.sample_stamp);
    s.signal("lambda", "1/s", "output gain used this step", &tm_.lambda);
    s.signal("identifying", "", "1 while theta adapts", &identifying_, SignalFormat::kFlag);
    // The state it observed (x_m, v_m, x_s, v_s, x_t, v_t of the delayed samples, scaled as
    // eq. (9)) and its prediction at q(t_k): what the controller saw and what it expected.
    for (int i = 0; i < 6; ++i) {
      const std::string c = std::to_string(i + 1);
      for (std::size_t a = 0; a < n; ++a) {
        s.signal(axis_name("X" + c, a, n), "", "observed state X_k(" + c + ")" + axis_doc(a, n),
                 at(a).X.data() + i);
        s.signal(axis_name("xhat" + c, a, n), "",
                 "predicted state at q(t_k), component " + c + axis_doc(a, n),
                 at(a).xhat.data() + i);
      }
    }
  }
  void record(const CommandSample& cmd, const ControllerTelemetry& tm) {
    tm_ = tm;
    active_ = tm.active ? 1.0 : 0.0;
    identifying_ = tm.identifying ? 1.0 : 0.0;
    f_cs_ = cmd.f_cs;
    f_cm_ = cmd.f_cm;
  }

  Controller controller_;
  fw::In<DeviceSample>& master_;
  fw::In<DeviceSample>& slave_;
  fw::In<DeviceSample>& master_alive_;
  fw::In<DeviceSample>& slave_alive_;
  fw::Out<CommandSample>& command_;
  const bool record_inputs_;
  RecordedInputs inputs_;
  bool frozen_ = false;
  double frozen_since_ = 0.0;  // when the safe episode that froze the core began
  bool was_safe_ = false;
  double round_trip_ = 0.0;  // d of the newest slave sample's measurement
  double rt_stamp_ = -1.0;   // that sample's stamp
  // What the core last computed: a frozen controller publishes and records it (inactive)
  // rather than zeros, which read as a delay and theta dropping to 0.
  ControllerTelemetry last_;
  ControllerTelemetry tm_;
  double active_ = 0.0, identifying_ = 0.0;
  AxisValues f_cs_{}, f_cm_{};
};

// The constant-delay controller of the paper's ref. [1]: m = t - d0, nothing measured.
struct ConstantDelayParams : AdaptiveMpcParams {
  ConstantDelayParams() {
    constant_only_ = true;
    delay_model = "constant";
  }
};

class ConstantDelayComponent final : public AdaptiveMpcComponent {
 public:
  using Params = ConstantDelayParams;
  ConstantDelayComponent(const ConstantDelayParams& p, fw::Setup& s) : AdaptiveMpcComponent(p, s) {}
};

}  // namespace

TETHER_COMPONENT(AdaptiveMpcComponent, "controller/adaptive-mpc",
                 "The paper's adaptive model-predictive controller for variable delay");
TETHER_COMPONENT(ConstantDelayComponent, "controller/constant-delay",
                 "The constant-delay predictive controller of the paper's ref. [1]");

}  // namespace tether
