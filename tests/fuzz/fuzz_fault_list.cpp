// libFuzzer harness: a relay's fault list (`faults:` of a relay section or a soak spec), read
// from the YAML document `{faults: [...]}` over a 100 s run. A bad fault is a DeploymentError
// naming its key; the YAML parser's own errors are the loader's to wrap, not this reader's.
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <string>

#include "runtime/config/relay_fault_loader.h"
#include "runtime/config/yaml_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(reinterpret_cast<const char*>(data), size));
  } catch (const YAML::Exception&) {
    return 0;
  }
  if (!root.IsMap()) return 0;
  tether::runtime::Source src;
  src.file = "faults.yaml";
  try {
    const tether::runtime::MapReader top(src, root, "");
    tether::runtime::parse_relay_faults(top, "faults", 100.0,
                                        tether::runtime::shorthand_channel_names());
  } catch (const tether::runtime::DeploymentError&) {
  }
  return 0;
}
