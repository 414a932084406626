#include "controller/controller.h"

#include <algorithm>
#include <cmath>

#include "common/param_error.h"

namespace tether {
ControllerParams ControllerParams::for_axis(std::size_t axis) const {
  ControllerParams p = *this;
  p.axes = 1;
  p.contact_normal.clear();
  if (axis > 0) {
    p.known.master = master_axis[axis];
    p.known.slave = slave_axis[axis];
    p.u_init = u_init_axis[axis];
  }
  return p;
}

model::ControllerCoreConfig ControllerParams::core_config(std::size_t axis) const {
  const ControllerParams p = for_axis(axis);
  model::ControllerCoreConfig c;
  c.known = p.known;
  c.gains = p.gains;
  c.period_s = p.period_s;
  c.max_round_trip_s = p.max_round_trip_s;
  c.predictor = p.predictor;
  c.u_init = p.u_init;
  if (p.delay_model == DelayModelKind::kKnown) c.known_delay = p.known_delay;
  return c;
}

void ControllerParams::validate_frame() const {
  if (contact_normal.empty()) return;
  require(axes > 1, "contact_normal", contact_normal.size(), "needs more than one axis");
  require(contact_normal.size() == axes, "contact_normal", contact_normal.size(),
          "needs one entry per axis (axes: " + std::to_string(axes) + ")");
  double sq = 0.0;
  for (double c : contact_normal) sq += c * c;
  require(sq > 0.0 && std::isfinite(sq), "contact_normal", sq, "must be a non-zero vector");
  // A rotated frame decouples the wall only if the devices look the same along every axis.
  for (std::size_t i = 1; i < axes; ++i) {
    const auto same = [](const model::Impedance& a, const model::Impedance& b) {
      return a.mass == b.mass && a.damping == b.damping && a.stiffness == b.stiffness;
    };
    if (!same(master_axis[i], known.master) || !same(slave_axis[i], known.slave)) {
      throw ParamError("contact_normal", "needs the same device model on every axis (axis " +
                                             std::to_string(i) +
                                             " differs): in a rotated frame they would couple");
    }
  }
}

void ControllerParams::validate() const {
  require(axes >= 1 && axes <= kMaxAxes, "axes", axes,
          "must be in [1, " + std::to_string(kMaxAxes) + "]");
  validate_frame();
  if (axes > 1) {
    for (std::size_t i = 0; i < axes; ++i) for_axis(i).validate();
    return;
  }
  require_positive(period_s, "period_s");
  require_positive(known.tool.mass, "tool.mass");
  require_non_negative(known.tool.damping, "tool.damping");
  require_non_negative(known.tool.stiffness, "tool.stiffness");
  require(known.alpha_p != 0.0, "alpha_p", known.alpha_p, "must be non-zero");
  require(known.alpha_f != 0.0, "alpha_f", known.alpha_f, "must be non-zero");
  for (int i = 0; i < 2; ++i) require(gains.omega(i) < 0.0, "omega", gains.omega(i), "must be < 0");
  for (int i = 0; i < 6; ++i) {
    require(gains.upsilon(i) < 0.0, "upsilon", gains.upsilon(i), "must be < 0");
    require(gains.p(i) > 0.0, "p", gains.p(i), "must be > 0");
  }
  require_positive(gains.lambda, "lambda");
  for (int i = 0; i < model::kThetaSize; ++i) {
    const std::string n = std::to_string(i);
    require(gains.gamma(i) >= 0.0, "gamma[" + n + "]", gains.gamma(i), "must be >= 0");
    require(gains.theta_min(i) <= gains.theta_max(i), "theta_min[" + n + "]", gains.theta_min(i),
            "must be <= theta_max (" + to_text(gains.theta_max(i)) + ")");
    require(gains.theta_init(i) >= gains.theta_min(i) && gains.theta_init(i) <= gains.theta_max(i),
            "theta_init[" + n + "]", gains.theta_init(i), "must lie within the bounds");
  }
  // det B_R is bilinear in (1/M1, 1/M2): its extremes over the bounds are at the corners, so
  // one sign there keeps B_R invertible for every estimate the projection allows
  // (docs/design/controller-math.md, "Invertibility of B_R").
  const model::TeleopModel model(known);
  double lo = 1e300;
  double hi = -1e300;
  for (double p3 : {gains.theta_min(2), gains.theta_max(2)}) {
    for (double p7 : {gains.theta_min(6), gains.theta_max(6)}) {
      model::Theta th = gains.theta_init;
      th(2) = p3;
      th(6) = p7;
      model::Mat6 A;
      model::Mat62 B;
      model::Vec6 b;
      model.build(th, A, B, b);
      const double det = model::TeleopModel::det2(model::TeleopModel::controlled_rows(B));
      lo = std::min(lo, det);
      hi = std::max(hi, det);
    }
  }
  require(lo > 1e-6 || hi < -1e-6, "theta_min", lo,
          "bounds of 1/M1 and 1/M2 allow a singular input matrix (det B_R range [" + to_text(lo) +
              ", " + to_text(hi) + "])");
  if (gains.schedule.enabled) {
    const model::DelaySchedule& sc = gains.schedule;
    require_positive(sc.lambda_delay_product, "schedule.lambda_delay_product");
    require_positive(sc.lambda_min, "schedule.lambda_min");
    require(sc.lambda_min <= gains.lambda, "schedule.lambda_min", sc.lambda_min,
            "must be <= lambda (" + to_text(gains.lambda) + "), the schedule's upper end");
    require_positive(sc.lambda_rate, "schedule.lambda_rate");
    require_positive(sc.release_s, "schedule.release_s");
    require_non_negative(sc.rate_weight, "schedule.rate_weight");
    require_positive(sc.rate_filter_s, "schedule.rate_filter_s");
    require(sc.omega_min_ratio > 0.0 && sc.omega_min_ratio <= 1.0, "schedule.omega_min_ratio",
            sc.omega_min_ratio, "must be in (0, 1]");
  }
  require_positive(max_round_trip_s, "max_round_trip_s");
  if (delay_model == DelayModelKind::kKnown) {
    require(known_delay != nullptr, "known_delay", "none", "delay_model known needs a profile");
  }
  if (delay_model == DelayModelKind::kConstant) {
    require_non_negative(constant_delay_s, "constant_delay_s");
    require(constant_delay_s <= max_round_trip_s, "constant_delay_s", constant_delay_s,
            "must be <= max_round_trip_s (" + to_text(max_round_trip_s) + ")");
  }
}

Controller::Controller(const ControllerParams& params)
    : params_((params.validate(), params)), round_trip_(params.period_s, params.stamps) {
  framed_ = !params.contact_normal.empty();
  if (framed_) {
    frame_ = frame_of(params.contact_normal, params.axes);
    // The initial command the devices hold, seen in the frame.
    std::array<model::Vec2, kMaxAxes> u = zeros<model::Vec2, kMaxAxes>();
    for (std::size_t i = 0; i < params.axes; ++i) {
      for (std::size_t j = 0; j < params.axes; ++j) {
        u[i] += frame_[i][j] * params.u_init_of(j);
      }
    }
    params_.u_init = u[0];
    for (std::size_t i = 1; i < params.axes; ++i) params_.u_init_axis[i] = u[i];
  }
  for (std::size_t i = 0; i < params.axes; ++i) axes_.push_back(std::make_unique<Axis>(params_, i));
}

// Gram-Schmidt from the normal through the device axes: the first row is the normal, the
// others complete an orthonormal basis (a device axis too parallel to those before is skipped).
Controller::Frame Controller::frame_of(const std::vector<double>& normal, std::size_t axes) {
  Frame f{};
  std::size_t rows = 0;
  const auto add = [&](AxisValues v) {
    for (std::size_t r = 0; r < rows; ++r) {
      double dot = 0.0;
      for (std::size_t j = 0; j < axes; ++j) dot += v[j] * f[r][j];
      for (std::size_t j = 0; j < axes; ++j) v[j] -= dot * f[r][j];
    }
    double sq = 0.0;
    for (std::size_t j = 0; j < axes; ++j) sq += v[j] * v[j];
    if (sq < 1e-12) return;
    for (std::size_t j = 0; j < axes; ++j) f[rows][j] = v[j] / std::sqrt(sq);
    ++rows;
  };
  AxisValues n{};
  for (std::size_t j = 0; j < axes; ++j) n[j] = normal[j];
  add(n);
  for (std::size_t e = 0; e < axes && rows < axes; ++e) {
    AxisValues u{};
    u[e] = 1.0;
    add(u);
  }
  return f;
}

void Controller::to_frame(const DeviceSample& in, DeviceSample& out) const {
  out = in;
  const std::size_t n = axes_.size();
  for (std::size_t i = 0; i < n; ++i) {
    out.x[i] = out.v[i] = out.force[i] = 0.0;
    for (std::size_t j = 0; j < n; ++j) {
      out.x[i] += frame_[i][j] * in.x[j];
      out.v[i] += frame_[i][j] * in.v[j];
      out.force[i] += frame_[i][j] * in.force[j];
    }
  }
}

void Controller::from_frame(AxisValues& f) const {
  const std::size_t n = axes_.size();
  AxisValues w{};
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t i = 0; i < n; ++i) w[j] += frame_[i][j] * f[i];
  }
  f = w;
}

double Controller::predicted_m(double t_k) const {
  switch (params_.delay_model) {
    case DelayModelKind::kKnown:
      return params_.known_delay->m(t_k);
    case DelayModelKind::kConstant:
      return t_k - params_.constant_delay_s;
    case DelayModelKind::kMeasured:
    default:
      // Holding the round trip predicts that m advances one period per period.
      return round_trip_.m() + params_.period_s;
  }
}

// Nothing has made the round trip yet: keep sending the command the devices started with,
// which is also what the controller's history assumes (docs/design/controller-math.md,
// "Initial state"). A device that restarted has no command in force either: the core, stepped
// by one tick at a time, cannot skip these ticks, so it restarts from the measurements once
// echoes come back; meanwhile the devices get the last command it computed, as a held stream
// would have left them.
void Controller::hold(ControllerOutput& out) {
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    const model::AdaptivePredictiveController& core = axes_[i]->core;
    const model::Vec2 u = core.started() ? core.last().u : params_.u_init_of(i);
    if (core.started()) restart_pending_ = true;
    out.command.f_cs[i] = u(0);
    out.command.f_cm[i] = u(1);
  }
  if (framed_) {
    from_frame(out.command.f_cs);
    from_frame(out.command.f_cm);
  }
  out.telemetry = telemetry_;  // the last step's, marked as not running
  out.telemetry.active = false;
  out.telemetry.identifying = false;
}

// A (re)start of every axis' core from these measurements, keeping what each learnt.
void Controller::start_axes(long k, const DeviceSample& ms, const DeviceSample& ss) {
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    Axis& a = *axes_[i];
    a.tool.reset(ms.x[i], ms.v[i], ms.force[i], ss.force[i]);
    const model::Theta learnt = a.core.started() ? a.core.last().theta : a.resumed_theta;
    a.core.start(k, a.core.started() || resumed_ ? &learnt : nullptr);
  }
}

// The synthesized tool lives on the sample clock too: it advances by the periods the sample
// moved on, the forces interpolated across them, and stands still on a stale sample (it would
// otherwise drift under a force nobody measured).
void Controller::advance_tools(const DeviceSample& ms, const DeviceSample& ss, double& advance) {
  if (!params_.gains.sample_clock) {
    for (std::size_t i = 0; i < axes_.size(); ++i) axes_[i]->tool.step(ms.force[i], ss.force[i]);
    return;
  }
  advance = std::max(0.0, ss.stamp - sample_time_);
  sample_time_ = std::max(sample_time_, ss.stamp);
  const long n = std::lround(advance / params_.period_s);
  for (std::size_t ax = 0; ax < axes_.size(); ++ax) {
    model::VirtualTool& tool = axes_[ax]->tool;
    const model::Vec2 f0 = tool.force_prev();
    for (long i = 1; i <= n; ++i) {
      const double a = static_cast<double>(i) / static_cast<double>(n);
      tool.step(f0(0) + a * (ms.force[ax] - f0(0)), f0(1) + a * (ss.force[ax] - f0(1)));
    }
  }
}

void Controller::telemetry(const model::ControllerStep& s, std::size_t axis, const model::Vec6& X) {
  AxisTelemetry& a = axes_[axis]->tm;
  a.X = X;
  a.xhat = s.xhat;
  a.theta = s.theta;
  a.y = s.y;
  if (axis > 0) return;
  ControllerTelemetry& tm = telemetry_;
  tm.X = X;
  tm.xhat = s.xhat;
  tm.theta = s.theta;
  tm.y = s.y;
}

ControllerOutput Controller::step(long k, const ControllerInputs& in) {
  const double t_k = static_cast<double>(k) * params_.period_s;
  ControllerOutput out;
  out.command.seq = static_cast<std::uint64_t>(k);
  out.command.sent_at = t_k;
  if (in.commands_refused) refused_until_ = t_k;

  const bool have = in.master && in.slave && in.master->has_command && in.slave->has_command;
  const bool after_outage = !suspended_ || (have && in.master->stamp > suspended_since_ &&
                                            in.slave->stamp > suspended_since_);
  if (!have || !after_outage) {
    hold(out);
    return out;
  }
  // In the contact frame when there is one (copies: the inputs are the ports' samples).
  if (framed_) {
    to_frame(*in.master, master_frame_);
    to_frame(*in.slave, slave_frame_);
  }
  const DeviceSample& ms = framed_ ? master_frame_ : *in.master;
  const DeviceSample& ss = framed_ ? slave_frame_ : *in.slave;
  const bool fresh = ss.stamp > last_slave_stamp_;
  last_slave_stamp_ = std::max(last_slave_stamp_, ss.stamp);

  const bool had_estimate = round_trip_.has_value();
  const double m_pred = had_estimate ? predicted_m(t_k) : 0.0;
  double m_k;
  if (fresh) {
    m_k = round_trip_.update(t_k, {ss.stamp, ss.command_sent_at, ss.command_applied_at});
  } else {
    m_k = round_trip_.hold(t_k);
  }
  const double m_measured = m_k;
  if (params_.delay_model == DelayModelKind::kConstant) m_k = t_k - params_.constant_delay_s;

  double advance = -1.0;  // the core's "one period"
  if (!axes_[0]->core.started() || restart_pending_) {
    // After a safe-mode restart the history before k holds u_init, which the devices never
    // applied (they held): nothing before this tick may be identified from.
    if (restart_pending_ || resumed_) {
      refused_until_ = std::max(refused_until_, t_k - params_.period_s);
    }
    start_axes(k, ms, ss);
    restart_pending_ = false;
    resumed_ = false;
    suspended_ = false;
    sample_time_ = ss.stamp;
  } else {
    advance_tools(ms, ss, advance);
  }
  // The echo says which command the slave last applied: once it was sent after the last
  // refused tick, every command in the window behind X_k was applied as the history says.
  const bool identify = !in.commands_refused && m_measured > refused_until_;
  const double alpha_p = params_.known.alpha_p;
  const model::ControllerStep* s0 = nullptr;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    Axis& a = *axes_[i];
    const model::Vec6 X =
        model::to_state(alpha_p, ms.x[i], ms.v[i], ss.x[i], ss.v[i], a.tool.x(), a.tool.v());
    const model::ControllerStep& s = a.core.step(k, X, m_k, advance, identify);
    out.command.f_cs[i] = s.u(0);
    out.command.f_cm[i] = s.u(1);
    telemetry(s, i, X);
    if (i == 0) s0 = &s;
  }
  if (framed_) {
    from_frame(out.command.f_cs);
    from_frame(out.command.f_cm);
  }
  // What the link shares: the same on every axis (one m_k, one known delay).
  ControllerTelemetry& tm = telemetry_;
  tm.active = true;
  tm.m = s0->m;
  tm.d = t_k - m_measured;
  tm.q = s0->q_end;
  tm.qdot = s0->qdot;
  tm.dd_dt = round_trip_.rate();
  tm.margin = 1.0 - tm.dd_dt;
  tm.model_error = had_estimate ? m_measured - m_pred : 0.0;
  tm.sample_stamp = ss.stamp;
  tm.lambda = s0->lambda;
  tm.identifying = identify;
  out.telemetry = tm;
  return out;
}

void Controller::resume(const model::Theta* theta, double t_last) {
  const model::ControllerGains& g = params_.gains;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    axes_[i]->resumed_theta = theta[i].cwiseMax(g.theta_min).cwiseMin(g.theta_max);
  }
  resumed_ = true;
  suspended_ = true;
  suspended_since_ = t_last;
}

}  // namespace tether
