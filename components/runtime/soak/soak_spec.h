// A soak spec: a deployment, a duration, the constraints the run must hold and a schedule of
// faults. Parsed strictly (yaml_reader): an unknown key or constraint, a fault after the end
// of the run or on an unknown component is an error naming file:line and key, before
// anything starts.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/faults.h"

namespace tether::soak {

enum class FaultSite { kRelay, kKill, kMute };

using fw::FaultKind;
using fw::RelayFault;

struct SoakFault {
  FaultSite site = FaultSite::kRelay;
  std::string kind;       // loss, ..., blackout, kill, mute
  std::string component;  // "relay" for relay faults
  double at_s = 0.0;
  double duration_s = 0.0;        // kill: 0 (the restart is the launcher's)
  RelayFault relay;               // site == kRelay
  double recover_within_s = 0.0;  // the bound on recovery after the fault's end
  bool expect_safe = false;       // whether the safe mode must engage
  std::string describe() const;   // "spike x3 for 2 s", "kill -9 slave", ...
  double end_s() const { return at_s + duration_s; }
};

struct Constraints {
  std::optional<double> deadline_misses_max;          // per topic
  std::optional<double> deadline_misses_max_percent;  // per topic, of its samples
  std::optional<double> input_age_p99_ms;
  std::optional<double> delay_model_error_p99_ms;
  std::optional<double> rms_xm_minus_xs_m;
  std::optional<double> max_xm_minus_xs_m;
  std::optional<double> rms_xm_minus_xt_m;
  std::optional<double> max_xm_minus_xt_m;
  bool no_unscheduled_restarts = false;
  std::optional<double> rss_growth_mb;  // per component
  std::optional<double> cpu_cores;      // all components together
};

struct SoakSpec {
  std::string source_path;
  std::string name;
  std::string deployment;              // resolved path
  std::vector<std::string> overrides;  // for the deployment (set:), in order
  double duration_s = 0.0;
  double period_s = 1e-3;  // the deployment's
  std::size_t axes = 1;    // the deployment's: its tables have a column per axis above 1
  std::uint64_t seed = 1;
  double progress_s = 10.0;    // a progress line this often when not on a terminal
  double rss_warmup_s = 20.0;  // RSS growth is measured from this long after each start
  double sample_s = 1.0;       // RSS / CPU sampling period
  Constraints constraints;
  std::vector<SoakFault> faults;  // sorted by at_s
  // The relay's part of the schedule as YAML, for `--set <relay>.faults=...`.
  std::string relay_faults_yaml;
  std::vector<std::string> components;  // the deployment's instances, in start order
  std::string relay;                    // the relay the faults go to ("" if none)
  std::string relay_key;                // its section's dotted key (relay, components.net)
};

// Loads SPEC; `overrides` are "key=value" on the spec itself (e.g. tightened constraints),
// duration (> 0) replaces duration_s. Throws runtime::DeploymentError. Also loads and
// validates the deployment with the soak's overrides, so a bad deployment fails here too.
SoakSpec load_soak_spec(const std::string& path, const std::vector<std::string>& overrides,
                        std::optional<double> duration);

// The --set list the components get: the spec's, then duration and the relay faults.
std::vector<std::string> deployment_overrides(const SoakSpec& s);

}  // namespace tether::soak
