// `tether run` (every component its own process) and `tether component` (one of them).
#pragma once

#include <string>
#include <vector>

namespace tether::cli {

struct RunOptions {
  std::string deployment;
  std::string out;
  std::vector<std::string> overrides;
  bool restart = false;
  bool quiet = false;
};

struct ComponentOptions {
  std::string name;
  std::string deployment;
  std::vector<std::string> overrides;
  std::string run_dir;
};

int run_run(const RunOptions& o, const std::string& self_exe);
int run_component(const ComponentOptions& o);

}  // namespace tether::cli
