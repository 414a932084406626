// `tether run` (every component its own process) and `tether component` (one of them).
#pragma once

#include <string>
#include <vector>

namespace tether::runtime {
struct Deployment;
}

namespace tether::cli {

// With `dds.security` set: checks the keystore for these participants before anything
// starts; on a refusal prints it (the deployment file, the key, the keystore file and the
// participant) and returns false (the command then exits 2). Without it: true.
bool keystore_ok(const std::string& deployment_path, const runtime::Deployment& d,
                 const std::vector<std::string>& participants);

struct RunOptions {
  std::string deployment;
  std::string out;
  std::vector<std::string> overrides;
  bool restart = false;
  bool quiet = false;
  bool lockstep = false;  // --lockstep: the deployment key lockstep=true
};

struct ComponentOptions {
  std::string name;
  std::string deployment;
  std::vector<std::string> overrides;
  std::string run_dir;
};

// `tether launch FILE --host NAME`: the components of one host (run by `tether deploy`).
struct LaunchHostOptions {
  std::string deployment;
  std::string host;
  std::string out;
  std::vector<std::string> overrides;
  bool restart = false;
};

// `tether deploy FILE`: every host through its runner.
struct DeployOptions {
  std::string deployment;
  std::string out;
  std::vector<std::string> overrides;
  bool restart = false;
  bool quiet = false;
};

int run_run(const RunOptions& o, const std::string& self_exe);
int run_launch(const LaunchHostOptions& o, const std::string& self_exe);
int run_deploy(const DeployOptions& o, const std::string& self_exe);
int run_component(const ComponentOptions& o);

}  // namespace tether::cli
