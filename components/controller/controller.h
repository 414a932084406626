// The controller component: turns the newest delayed device samples into the 6-state X_k
// (synthesising the virtual tool from the delayed forces), measures m_k from the echoed
// command stamps on its own clock, runs the adaptive predictive controller and stamps the
// command it sends. Real-time safe after construction.
//
// On N axes it runs one core (identifier, predictor, tool) per axis, all on the one link's
// measured m_k and known q(t): the axes are taken as decoupled (docs/design/multi-axis.md).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "common/samples.h"
#include "model/adaptive_controller.h"
#include "model/delay_model.h"
#include "model/virtual_tool.h"

namespace tether {

// An array of Eigen vectors set to zero: Eigen's own default constructor leaves them as
// they were, which {} does not change.
template <class M, std::size_t N>
std::array<M, N> zeros() {
  std::array<M, N> a;
  for (M& m : a) m.setZero();
  return a;
}

enum class DelayModelKind {
  kKnown,     // m_k from stamps, the future from the deployment's known profile (the paper)
  kMeasured,  // m_k from stamps, the current round trip held for the future
  kConstant,  // m = t - d0: the constant-delay controller of the paper's ref. [1]
};

struct ControllerParams {
  double period_s = 1e-3;
  model::KnownDynamics known;
  model::ControllerGains gains;
  model::PredictorKind predictor = model::PredictorKind::kTwoStack;
  double max_round_trip_s = 0.5;
  DelayModelKind delay_model = DelayModelKind::kKnown;
  model::StampResolution stamps = model::StampResolution::kSubSample;
  double constant_delay_s = 0.0;
  model::Vec2 u_init = model::Vec2::Zero();
  std::shared_ptr<const model::KnownDelay> known_delay;  // required by kKnown
  // More axes than one: axis i's devices and initial command, for i >= 1. Axis 0's are
  // known.master/slave and u_init, held once: index 0 of these is not used.
  std::size_t axes = 1;
  std::array<model::Impedance, kMaxAxes> master_axis{}, slave_axis{};
  std::array<model::Vec2, kMaxAxes> u_init_axis = zeros<model::Vec2, kMaxAxes>();
  // Empty: each core runs on a device axis. Else a unit normal (one entry per axis): the cores
  // run in an orthonormal frame whose first axis is it, so a wall along it meets one core.
  std::vector<double> contact_normal;
  void validate() const;        // throws ParamError
  void validate_frame() const;  // contact_normal's part of it
  model::ControllerCoreConfig core_config(std::size_t axis = 0) const;  // for the math layer
  ControllerParams for_axis(std::size_t axis) const;  // a single-axis copy with axis i's plant
  const model::Vec2& u_init_of(std::size_t axis) const { return axis ? u_init_axis[axis] : u_init; }
};

struct ControllerInputs {
  const DeviceSample* master = nullptr;  // newest delivered; nullptr: none ever
  const DeviceSample* slave = nullptr;
  // The devices do not apply commands this tick: the host is in safe mode, or a device
  // reported that it holds. Identification then pauses until the devices echo a command
  // sent after the last such tick, since until then X_k answers to forces the history
  // does not contain (a holding slave, a force-free master).
  bool commands_refused = false;
};

struct ControllerTelemetry {
  bool active = false;  // false until both devices have echoed a command
  double d = 0.0;       // measured round trip t - m
  double m = 0.0;       // m_k used by the controller
  double q = 0.0;       // q(t_k): the end of the prediction horizon
  double qdot = 1.0;
  double dd_dt = 0.0;         // measured rate of the round trip
  double margin = 1.0;        // 1 - dd/dt: the paper needs it > 0 (16)
  double model_error = 0.0;   // measured m - the delay model's own prediction of it
  double sample_stamp = 0.0;  // when the slave sample behind m was taken (device clock)
  model::Vec6 X = model::Vec6::Zero();
  model::Vec6 xhat = model::Vec6::Zero();  // the prediction X̂(q(t_k))
  model::Theta theta = model::Theta::Zero();
  model::Vec2 y = model::Vec2::Zero();
  double lambda = 0.0;       // output gain λ used this step (scheduled in the robust profile)
  bool identifying = false;  // θ̂ adapted this step (false from a refused command until its echo)
};

// One axis' core: what it observed and predicted, and its estimate (axis 0's are also in
// ControllerTelemetry). Kept apart so that the telemetry a step returns stays as small as on
// one axis: it is copied a few times a tick.
struct AxisTelemetry {
  model::Vec6 X = model::Vec6::Zero();
  model::Vec6 xhat = model::Vec6::Zero();
  model::Theta theta = model::Theta::Zero();
  model::Vec2 y = model::Vec2::Zero();
};

struct ControllerOutput {
  CommandSample command;
  ControllerTelemetry telemetry;
};

class Controller {
 public:
  explicit Controller(const ControllerParams& params);
  // Tick k at controller time t_k = k * period.
  ControllerOutput step(long k, const ControllerInputs& in);

  // Safe mode from time `since`: the core restarts, keeping θ̂, since the commands in flight
  // no longer describe what the devices did. It restarts from the first measurements of
  // both devices taken after `since`: a delayed sample from before it shows a device as it
  // was before the outage (a killed one's last state), and starting the core there makes its
  // first commands pull toward a place the device left long ago. Until then it sends its last
  // command, as through any gap (in contact, a force-free command would let the wall push
  // the slave off it).
  void suspend(double since) {
    restart_pending_ = true;
    suspended_ = true;
    suspended_since_ = since;
  }

  // A restarted process, before its first step: continue with the estimates its predecessor
  // last recorded (what it learnt of the plant), from the first measurements of both devices
  // taken after its last row at `t_last`, identifying only once the devices echo one of its
  // own commands. θ̂ is projected into its bounds.
  // `theta` per axis (theta[0] for one axis).
  void resume(const model::Theta* theta, double t_last);
  void resume(const model::Theta& theta, double t_last) { resume(&theta, t_last); }

  std::size_t axes() const { return axes_.size(); }
  const model::AdaptivePredictiveController& core(std::size_t axis = 0) const {
    return axes_[axis]->core;
  }
  const model::RoundTripEstimator& round_trip() const { return round_trip_; }
  // Axis i's core as its last step left it (held through a gap and a freeze).
  const AxisTelemetry& axis_telemetry(std::size_t axis) const { return axes_[axis]->tm; }

 private:
  // One axis' core and the tool it synthesises from that axis' forces.
  struct Axis {
    Axis(const ControllerParams& p, std::size_t i)
        : core(p.core_config(i)), tool(p.known.tool, p.known.alpha_f, p.period_s) {}
    model::AdaptivePredictiveController core;
    model::VirtualTool tool;
    model::Theta resumed_theta = model::Theta::Zero();
    AxisTelemetry tm;
  };
  // The frame the cores run in (contact_normal): rows are its axes in device coordinates.
  using Frame = std::array<std::array<double, kMaxAxes>, kMaxAxes>;
  static Frame frame_of(const std::vector<double>& normal, std::size_t axes);
  void to_frame(const DeviceSample& in, DeviceSample& out) const;
  void from_frame(AxisValues& f) const;
  double predicted_m(double t_k) const;
  void hold(ControllerOutput& out);
  void start_axes(long k, const DeviceSample& ms, const DeviceSample& ss);
  void advance_tools(const DeviceSample& ms, const DeviceSample& ss, double& advance);
  void telemetry(const model::ControllerStep& s, std::size_t axis, const model::Vec6& X);

  ControllerParams params_;
  // alignas: GCC 12 at -O3 loads this array's rows in pairs with aligned SSE loads (movapd);
  // at an offset of 8 mod 16 in the object that faulted.
  alignas(16) Frame frame_{};
  bool framed_ = false;
  DeviceSample master_frame_, slave_frame_;  // the inputs in the frame (members: no per-step init)
  std::vector<std::unique_ptr<Axis>> axes_;
  model::RoundTripEstimator round_trip_;
  double last_slave_stamp_ = -1e300;
  double sample_time_ = 0.0;  // p of the newest sample the identification has used
  ControllerTelemetry telemetry_;
  bool restart_pending_ = false;
  bool suspended_ = false;         // restart pending after suspend(): wait for fresh samples
  double suspended_since_ = 0.0;   // samples stamped at or before it are from before the outage
  double refused_until_ = -1e300;  // send time of the newest command the devices refused
  bool resumed_ = false;           // the first start takes each axis' resumed_theta (resume())
};

}  // namespace tether
