// Test support: the paper's deployment, loaded from the project's own deployment/ folder,
// so tests and the main job share one source of truth for Table I.
#pragma once

#include <string>
#include <vector>

#include "runtime/deployment_loader.h"

namespace tether::test {

inline std::string source_path(const std::string& relative) {
  return std::string(TETHER_SOURCE_DIR) + "/" + relative;
}

inline runtime::Deployment paper_deployment(const std::vector<std::string>& overrides = {}) {
  return runtime::load_deployment(source_path("deployment/paper.yaml"), overrides);
}

}  // namespace tether::test
