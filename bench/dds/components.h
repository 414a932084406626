// `components`: CPU and memory of the six real component processes of `tether run`.
#pragma once

#include <string>

namespace tether::bench {

struct ComponentsOptions {
  double seconds = 10.0;
  int domain = 165;
  std::string deployment;
};
int components(const ComponentsOptions& o);

}  // namespace tether::bench
