// libFuzzer harness: the deployment loader with --set overrides. A bad deployment is a
// DeploymentError naming the file, line and key; anything else (a crash, a sanitizer report,
// another exception, a hang) is a defect.
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include <spdlog/spdlog.h>

#include "fuzz_input.h"
#include "runtime/config/deployment_loader.h"
#include "runtime/config/yaml_reader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> sets;
  const std::string text = tether::fuzz::split_sets(data, size, sets);
  const std::string path = tether::fuzz::as_file(reinterpret_cast<const std::uint8_t*>(text.data()),
                                                 text.size(), "deployment.yaml");
  try {
    tether::runtime::load_deployment(path, sets);
  } catch (const tether::runtime::DeploymentError&) {
  }
  std::remove(path.c_str());
  // Building the graph names a logger per instance; a process loads once, a fuzzer millions
  // of times with made-up names, which would fill spdlog's registry.
  spdlog::drop_all();
  return 0;
}
