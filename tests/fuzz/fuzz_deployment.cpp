// libFuzzer harness: the deployment loader with --set overrides. A bad deployment is a
// DeploymentError naming the file, line and key; anything else (a crash, a sanitizer report,
// another exception, a hang) is a defect.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "runtime/config/deployment_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tether::fuzz::load_as_file(data, size, "deployment.yaml",
                             [](const std::string& path, const std::vector<std::string>& sets) {
                               tether::runtime::load_deployment(path, sets);
                             });
  return 0;
}
