// `tether run`: every component its own process and participant on this machine. It waits
// for discovery (bounded), starts all of them on one epoch, runs for the deployment's
// duration and stops everything cleanly; then it writes the same run folder as `tether sim`.
//
// `tether launch FILE --host NAME` is the same loop for the components of one host, driven
// by `tether deploy` over its stdin and stdout: it prints READY once its components have
// discovered all their peers (on every host), starts on `START <CLOCK_REALTIME ns>` (each
// host converts the shared wall-clock epoch to its own monotonic clock), stops on `STOP` or
// when its stdin closes, reports `DIVERGED t` and `FAILED what`, and ends with
// `DONE <folder>` after writing that host's part of the run folder.
#pragma once

#include <string>
#include <vector>

#include "runtime/deployment.h"
#include "runtime/deployment_topology.h"

namespace tether::launch {

struct LaunchOptions {
  std::string self_exe;    // the tether binary, to start `tether component NAME`
  std::string deployment;  // the deployment file, as given
  std::vector<std::string> overrides;
  std::string resolved_yaml;
  std::string out;       // empty: runs/<deployment>-<UTC>
  bool restart = false;  // restart a component that dies (otherwise the run fails)
  bool quiet = false;
  std::string host;  // `launch --host`: only this host's components, coordinated by `deploy`
};

// The six components, in start order.
inline const auto& kComponents = runtime::kComponentNames;

// Returns the exit code: 0 for a completed run (diverged or not), 1 when a component died
// or discovery did not complete.
int run_distributed(const runtime::Deployment& d, const LaunchOptions& o);

}  // namespace tether::launch
