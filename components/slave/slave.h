// Slave device (eq 4) in contact with the environment's wall (eq 5). Same device logic as
// the master: commands at their arrival times, RK4 at a 0.1 ms sub-step, echo of the
// command in force; its measured force is the contact force f_e.
#pragma once

#include "common/device_integrator.h"
#include "common/device_params.h"
#include "common/samples.h"
#include "model/device_dynamics.h"

namespace tether {

struct SlaveInputs {
  const EnvironmentSample* env = nullptr;  // newest contact law; nullptr: free space
  const DeliveredCommand* commands = nullptr;
  std::size_t n_commands = 0;
  bool safe = false;  // safe mode: hold the position where it was entered, ignore commands
};

class SlaveDevice {
 public:
  // `axes`: how many the device has (the deployment's); the parameters give them.
  SlaveDevice(const DeviceParams& params, std::size_t axes, double t0);
  DeviceSample step(double t, const SlaveInputs& in);
  // Restart after the process died: resume from the state recorded at t_last. The next step
  // that has the environment's law first advances across the outage as physics had it: the
  // slave holding where it was (its safe mode), against the wall if it was in contact.
  void resume(const model::AxesState& last, double t_last);
  bool resuming() const { return resume_pending_; }
  const DeviceIntegrator& integrator() const { return integ_; }
  // Refuse implausible commands (common/device_integrator.h) on a loop of this period.
  void check_commands(double period_s) { integ_.set_checks(params_.command_checks(period_s)); }

 private:
  DeviceSample sample(double t) const;

  DeviceParams params_;
  DeviceIntegrator integ_;
  std::array<model::Impedance, kMaxAxes> device_{};
  EnvironmentSample env_;  // no walls until the environment's law arrives: free space
  bool holding_ = false;
  AxisValues hold_x_{};
  bool resume_pending_ = false;
  bool has_env_ = false;
};

}  // namespace tether
