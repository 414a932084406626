// Slave device (eq 4) in contact with the environment's wall (eq 5). Same device logic as
// the master: commands at their arrival times, RK4 at a 0.1 ms sub-step, echo of the
// command in force; its measured force is the contact force f_e.
#pragma once

#include "common/device_integrator.h"
#include "common/device_params.h"
#include "common/samples.h"

namespace tether {

struct SlaveInputs {
  const EnvironmentSample* env = nullptr;  // newest contact law; nullptr: free space
  const DeliveredCommand* commands = nullptr;
  std::size_t n_commands = 0;
  bool safe = false;  // safe mode: hold the position where it was entered, ignore commands
};

class SlaveDevice {
 public:
  SlaveDevice(const DeviceParams& params, double t0);
  DeviceSample step(double t, const SlaveInputs& in);
  const DeviceIntegrator& integrator() const { return integ_; }

 private:
  DeviceParams params_;
  DeviceIntegrator integ_;
  EnvironmentSample env_;
  bool holding_ = false;
  double hold_x_ = 0.0;
};

}  // namespace tether
