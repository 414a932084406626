// libFuzzer harness: the soak spec loader (which also loads the deployment it names). A bad
// spec is a DeploymentError naming the file, line and key; anything else is a defect.
#include <cstddef>
#include <cstdint>

#include "fuzz_input.h"
#include "runtime/soak/soak_spec.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  tether::fuzz::load_as_file(data, size, "soak.yaml",
                             [](const std::string& path, const std::vector<std::string>& sets) {
                               tether::soak::load_soak_spec(path, sets, std::nullopt);
                             });
  return 0;
}
