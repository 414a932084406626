// A deployment: everything one run needs, parsed and validated once from YAML before
// anything starts. Component parameter structs are embedded as they are, so the same
// validated values reach the lockstep executor and, later, the DDS host.
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "common/device_params.h"
#include "controller/controller.h"
#include "environment/environment.h"
#include "operator/operator.h"
#include "relay/relay.h"

namespace tether::runtime {

struct DivergenceLimits {
  double max_position_m = 1.0;
  double max_command_n = 1e4;
};

struct Deployment {
  std::string name;         // the file's stem unless `name:` says otherwise
  std::string source_path;  // the file it came from
  double period_s = 1e-3;
  double duration_s = 0.0;
  double metrics_from_s = 1.0;
  // Windows [from, to] of steady contact, for the steady-contact force metric.
  std::vector<std::pair<double, double>> steady_windows;
  DivergenceLimits divergence;
  OperatorParams operator_params;
  DeviceParams master;
  DeviceParams slave;
  EnvironmentParams environment;
  RelayParams relay;
  ControllerParams controller;
  std::string relay_description;  // how tau1 and tau2 were given, for the summary
};

}  // namespace tether::runtime
