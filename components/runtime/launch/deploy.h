// `tether deploy FILE`: runs a deployment across its hosts. It starts `tether launch FILE
// --host NAME` on every host through that host's runner (`ssh ADDRESS` by default; any
// command prefix, e.g. `ip netns exec NS`), streams their logs behind the host's name, waits
// (bounded) until every host is READY, starts all of them on one wall-clock epoch, stops
// everything on Ctrl-C or when any host fails, then gathers each host's part of the run
// folder through its runner (`tar`) and writes one run folder with one summary.
#pragma once

#include <string>
#include <vector>

#include "runtime/config/deployment.h"
#include "runtime/record/run_inputs.h"

namespace tether::launch {

struct DeployOptions {
  std::string self_exe;    // the tether binary here; hosts use theirs (hosts.NAME.tether)
  std::string deployment;  // the deployment file; the same path must hold it on every host
  std::vector<std::string> overrides;
  std::string resolved_yaml;
  std::vector<runtime::RunInput> inputs;  // files it reads, copied into the run folder
  std::string out;                        // empty: runs/<deployment>-<UTC>
  bool restart = false;
  bool quiet = false;
  bool secured = false;  // dds.security on: each host gets its own keys (host_keys.h)
};

// 0 when every host completed; 1 when a host failed, never came up, or was interrupted.
int run_deploy(const runtime::Deployment& d, const DeployOptions& o);

}  // namespace tether::launch
