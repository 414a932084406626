// Master device held by the operator (eqs 1-3). Each period it applies the commands the
// relay delivered at their arrival times, integrates the coupled master-arm dynamics with
// RK4 at a 0.1 ms sub-step, and publishes its state, the hand force f_h and the echo of the
// command in force.
#pragma once

#include "common/device_integrator.h"
#include "common/device_params.h"
#include "common/samples.h"

namespace tether {

struct MasterInputs {
  const OperatorSample* op = nullptr;  // newest operator sample; nullptr: none yet (no hand)
  const DeliveredCommand* commands = nullptr;
  std::size_t n_commands = 0;
  bool safe = false;  // safe mode: the master renders no force (commands are not applied)
};

class MasterDevice {
 public:
  // `axes`: how many the device has (the deployment's); the parameters give them.
  MasterDevice(const DeviceParams& params, std::size_t axes, double t0);
  DeviceSample step(double t, const MasterInputs& in);
  // Restart after the process died: resume from the state recorded at t_last. The next step
  // that has the operator's law first advances across the outage as physics had it: no force
  // rendered (nobody commanded the device), the arm holding the intent it has then.
  void resume(const model::AxesState& last, double t_last);
  bool resuming() const { return resume_pending_; }
  const DeviceIntegrator& integrator() const { return integ_; }
  // Refuse implausible commands (common/device_integrator.h) on a loop of this period.
  void check_commands(double period_s) { integ_.set_checks(params_.command_checks(period_s)); }

 private:
  void couple(const OperatorSample* op);  // takes the hand's newest law

  DeviceParams params_;
  std::array<model::Impedance, kMaxAxes> device_{};
  std::array<model::MasterArmDynamics, kMaxAxes> dyn_{};
  DeviceIntegrator integ_;
  OperatorSample op_;  // the hand's law currently coupled to the device
  bool has_op_ = false;
  bool resume_pending_ = false;
};

}  // namespace tether
