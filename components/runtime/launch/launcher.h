// `tether run`: every component its own process and participant on this machine. It waits
// for discovery (bounded), starts all of them on one epoch, runs for the deployment's
// duration and stops everything cleanly; then it writes the same run folder as `tether sim`.
//
// `tether launch FILE --host NAME` is the same loop for the components of one host, driven
// by `tether deploy` over its stdin and stdout: it prints READY once its components have
// discovered all their peers (on every host), starts on `START <CLOCK_REALTIME ns>` (each
// host converts the shared wall-clock epoch to its own monotonic clock), stops on `STOP` or
// when its stdin closes, reports `DIVERGED t` and `FAILED what`, and ends with
// `DONE <folder>` after writing that host's part of the run folder (protocol.h).
// Both go through the phases of run_lifecycle.h.
#pragma once

#include <sys/types.h>

#include <functional>
#include <string>
#include <vector>

#include "runtime/config/deployment.h"
#include "runtime/record/run_inputs.h"

namespace tether::launch {

// What a hook may do to the running components (a soak's faults). Valid inside the hook.
class RunControl {
 public:
  virtual ~RunControl() = default;
  // Signals a running component; false if it is not running. A component killed this way
  // is restarted when LaunchOptions::restart is set.
  virtual bool kill(const std::string& name, int sig) = 0;
  // One line on its stdin (protocol.h, e.g. protocol::format(protocol::mute(0.5))).
  virtual bool send(const std::string& name, const std::string& line) = 0;
  virtual pid_t pid(const std::string& name) const = 0;  // -1 when not running
  virtual int restarts(const std::string& name) const = 0;
};

struct LaunchHooks {
  // Called from the run loop (about every 5 ms) from START until the components are done,
  // with t the time since the common epoch [s].
  std::function<void(double t, RunControl&)> on_tick;
};

struct LaunchOptions {
  std::string self_exe;    // the tether binary, to start `tether component NAME`
  std::string deployment;  // the deployment file, as given
  std::vector<std::string> overrides;
  std::string resolved_yaml;
  std::vector<runtime::RunInput> inputs;  // files it reads, copied into the run folder
  std::string out;                        // empty: runs/<deployment>-<UTC>
  bool restart = false;                   // restart a component that dies (otherwise the run fails)
  bool quiet = false;
  std::string host;  // `launch --host`: only this host's components, coordinated by `deploy`
  LaunchHooks hooks;
};

// Returns the exit code: 0 for a completed run (diverged or not), 1 when a component died
// or discovery did not complete.
int run_distributed(const runtime::Deployment& d, const LaunchOptions& o);

// How long after its duration a run may take to end: stopping, then each component writing
// its table, which grows with the run (an hour's controller CSV is 0.9 GB of text, written
// by six processes at once on two cores). 15 s, plus 10 s per million ticks.
inline double finish_allowance_s(const runtime::Deployment& d) {
  // A lockstep run has no clock: it may take longer than its duration. Each of its steps
  // gives up after 10 s without its inputs, so this only bounds a run that crawls: at up to
  // 5 ms a tick (about a hundred times its usual pace on this machine).
  const double crawl = d.lockstep ? 5e-3 * (d.duration_s / d.period_s) : 0.0;
  return 15.0 + crawl + 10.0 * (d.duration_s / d.period_s) * 1e-6;
}

}  // namespace tether::launch
