// Test support: the paper's deployment, loaded from the project's own deployment/ folder,
// so tests and the main job share one source of truth for Table I.
#pragma once

#include <string>
#include <vector>

#include "common/device_params.h"
#include "controller/adaptive_mpc_params.h"
#include "operator/operator.h"
#include "runtime/config/deployment_loader.h"
#include "runtime/sim/lockstep_executor.h"

namespace tether::test {

inline std::string source_path(const std::string& relative) {
  return std::string(TETHER_SOURCE_DIR) + "/" + relative;
}

inline runtime::Deployment paper_deployment(const std::vector<std::string>& overrides = {}) {
  return runtime::load_deployment(source_path("deployment/paper.yaml"), overrides);
}

// The controller of a six-section deployment as the Controller class takes it.
inline ControllerParams controller_params(const runtime::Deployment& d) {
  return runtime::params_of<AdaptiveMpcParams>(d, "controller").controller(d.period_s, d.axes);
}

inline const OperatorParams& operator_params(const runtime::Deployment& d) {
  return runtime::params_of<OperatorParams>(d, "operator");
}

inline const DeviceParams& device_params(const runtime::Deployment& d, const std::string& which) {
  return runtime::params_of<DeviceParams>(d, which);
}

// Where an instance's declared signal lives while the executor runs: read it in a row sink.
// A restart of that instance (LockstepExecutor::add_fault) declares its signals anew: the
// pointer then dangles.
inline const double* signal_of(runtime::LockstepExecutor& exec, const std::string& instance,
                               const std::string& signal) {
  const std::size_t n = exec.graph().index(instance);
  if (n == runtime::GraphEdge::kNone) throw std::invalid_argument("no instance " + instance);
  for (const auto& s : exec.graph().nodes()[n].setup->signals()) {
    if (s.name == signal) return s.value;
  }
  throw std::invalid_argument(instance + " declares no signal " + signal);
}

}  // namespace tether::test
