#include <stdexcept>

#include "runtime/dds/component_app.h"
#include "runtime/dds/controller_app.h"
#include "runtime/dds/device_apps.h"
#include "runtime/dds/relay_app.h"
#include "runtime/dds/source_apps.h"

namespace tether::dds {

std::unique_ptr<ComponentApp> make_component(const std::string& name, const runtime::Deployment& d,
                                             const std::string& run_dir) {
  if (name == "operator") return std::make_unique<OperatorApp>(d, run_dir);
  if (name == "environment") return std::make_unique<EnvironmentApp>(d, run_dir);
  if (name == "master") return std::make_unique<MasterApp>(d, run_dir);
  if (name == "slave") return std::make_unique<SlaveApp>(d, run_dir);
  if (name == "controller") return std::make_unique<ControllerApp>(d, run_dir);
  if (name == "relay") return std::make_unique<RelayApp>(d, run_dir);
  throw std::invalid_argument("unknown component '" + name +
                              "' (operator, master, slave, environment, controller, relay)");
}

}  // namespace tether::dds
