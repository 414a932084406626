#include "dds_commands.h"

#include <signal.h>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <iostream>
#include <sstream>

#include "runtime/config/deployment_loader.h"
#include "runtime/config/deployment_topology.h"
#include "runtime/dds/participant_app.h"
#include "runtime/dds/security_access.h"
#include "runtime/dds/table.h"
#include "runtime/dds/table_room.h"
#include "runtime/launch/deploy.h"
#include "runtime/launch/host_check.h"
#include "runtime/launch/launcher.h"
#include "runtime/launch/protocol.h"
#include "runtime/record/run_inputs.h"

namespace tether::cli {

bool keystore_ok(const std::string& path, const runtime::Deployment& d,
                 const std::vector<std::string>& participants) {
  try {
    dds::check_security(d, participants);
  } catch (const security::SecurityError& e) {
    const int line = d.dds.line_of("dds.security");
    const std::string where = line > 0 ? ":" + std::to_string(line) : line < 0 ? ": --set" : "";
    std::cerr << "error: " << path << where << ": dds.security.dir: " << e.what() << "\n";
    return false;
  }
  return true;
}

namespace {

// Loads and validates everything `run` and `component` need, QoS profiles included, before
// any process or file exists. Errors name the file, line and key; returns false on error.
// `inputs`: the files the run reads, to copy into its folder; `resolved` then names the
// copies (a host's part of a deploy leaves both to the deploy's folder).
// `participants`: those whose keys this process will use, checked with `dds.security` on
// (nullptr: every component instance).
bool load(const std::string& path, const std::vector<std::string>& overrides,
          runtime::Deployment& d, std::string* resolved,
          std::vector<runtime::RunInput>* inputs = nullptr,
          const std::vector<std::string>* participants = nullptr) {
  try {
    d = runtime::load_deployment(path, overrides);
    if (inputs) {
      *inputs = runtime::run_inputs(d, true);
      *resolved = runtime::resolved_yaml(d, overrides, true);
    } else if (resolved) {
      runtime::Source src;
      std::ostringstream os;
      os << runtime::load_tree(path, overrides, src);
      *resolved = os.str();
    }
  } catch (const runtime::DeploymentError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return false;
  }
  try {
    dds::check_profiles(dds::profiles_of(d));
  } catch (const dds::DdsError& e) {
    // Name the key that chose the profile or file, at its line when the file gave it.
    const std::string what = e.what();
    std::string key = "dds.qos_file";
    if (what.find("participant profile") != std::string::npos) key = "dds.participant_profile";
    if (what.find("'" + d.dds.periodic_profile + "'") != std::string::npos)
      key = "dds.periodic_profile";
    if (what.find("'" + d.dds.delayed_profile + "'") != std::string::npos)
      key = "dds.delayed_profile";
    if (what.find("'" + d.dds.event_profile + "'") != std::string::npos) key = "dds.event_profile";
    if (d.lockstep && what.find("'" + d.dds.lockstep_profile + "'") != std::string::npos)
      key = "dds.lockstep_profile";
    const int line = d.dds.line_of(key);
    const std::string where = line > 0 ? ":" + std::to_string(line) : line < 0 ? ": --set" : "";
    std::cerr << "error: " << path << where << ": " << key << ": " << what << "\n";
    return false;
  }
  return keystore_ok(path, d, participants ? *participants : dds::instance_names(d));
}

// The tables of `names` must fit in the spool (dds/table_room.h); false (and the error
// said) when they would not.
bool tables_fit(const std::string& path, const runtime::Deployment& d,
                const std::vector<std::string>& names) {
  const std::string bad = dds::check_table_room(d, names, dds::kTableSpoolRoot);
  if (bad.empty()) return true;
  std::cerr << "error: " << path << ": " << bad << "\n";
  return false;
}

// A lockstep run cannot restart a component: a new process cannot take up the steps of the
// one that died. False (and the error said) when both were asked for.
bool restart_allowed(const std::string& path, const runtime::Deployment& d, bool restart) {
  if (!d.lockstep || !restart) return true;
  std::cerr << "error: " << path
            << ": --restart: a lockstep run cannot restart a component (a new process cannot "
               "take up the steps of the one that died)\n";
  return false;
}

void on_stop(int) {
  dds::ParticipantApp::request_stop();
}

// What `run`, `launch` and `deploy` hand their launcher alike.
template <class Command, class Options>
Options launcher_options(const Command& o, const std::string& self_exe,
                         const std::string& resolved) {
  Options lo;
  lo.self_exe = self_exe;
  lo.deployment = o.deployment;
  lo.overrides = o.overrides;
  lo.resolved_yaml = resolved;
  lo.out = o.out;
  lo.restart = o.restart;
  return lo;
}

}  // namespace

int run_run(const RunOptions& given, const std::string& self_exe) {
  RunOptions o = given;
  if (o.lockstep) o.overrides.push_back("lockstep=true");  // so every process and the folder say so
  runtime::Deployment d;
  std::string resolved;
  std::vector<runtime::RunInput> inputs;
  if (!load(o.deployment, o.overrides, d, &resolved, &inputs)) return 2;
  if (!restart_allowed(o.deployment, d, o.restart)) return 2;
  if (!tables_fit(o.deployment, d, dds::instance_names(d))) return 2;
  auto lo = launcher_options<RunOptions, launch::LaunchOptions>(o, self_exe, resolved);
  lo.inputs = inputs;
  lo.quiet = o.quiet;
  try {
    return launch::run_distributed(d, lo);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

int run_launch(const LaunchHostOptions& o, const std::string& self_exe) {
  runtime::Deployment d;
  std::string resolved;
  const std::vector<std::string> none;  // the host's own keys are checked below
  if (!load(o.deployment, o.overrides, d, &resolved, nullptr, &none)) return 2;
  if (!restart_allowed(o.deployment, d, o.restart)) return 2;
  const runtime::Host* h = d.topology.find(o.host);
  if (!h) {
    std::string names;
    for (const auto& x : d.topology.hosts) names += (names.empty() ? "" : ", ") + x.name;
    std::cerr << "error: " << o.deployment << ": --host " << o.host << ": not a declared host"
              << (names.empty() ? " (the deployment has no hosts:)" : " (hosts: " + names + ")")
              << "\n";
    return 2;
  }
  const std::string bad = launch::check_host_interface(d, *h);
  if (!bad.empty()) {
    std::cerr << "error: " << bad << "\n";
    return 2;
  }
  std::vector<std::string> own;
  for (const auto& c : d.components) {
    if (d.topology.host_of(c.name) == h) own.push_back(c.name);
  }
  if (!keystore_ok(o.deployment, d, own)) return 2;
  auto lo = launcher_options<LaunchHostOptions, launch::LaunchOptions>(o, self_exe, resolved);
  lo.quiet = true;
  lo.host = o.host;
  try {
    return launch::run_distributed(d, lo);
  } catch (const std::exception& e) {
    std::cerr << "error: host " << o.host << ": " << e.what() << "\n";
    std::printf("%s\n", launch::protocol::format(launch::protocol::failed(e.what())).c_str());
    return 1;
  }
}

int run_deploy(const DeployOptions& o, const std::string& self_exe) {
  runtime::Deployment d;
  std::string resolved;
  std::vector<runtime::RunInput> inputs;
  if (!load(o.deployment, o.overrides, d, &resolved, &inputs)) return 2;
  if (!restart_allowed(o.deployment, d, o.restart)) return 2;
  if (!d.topology.distributed()) {
    std::cerr << "error: " << o.deployment
              << ": deploy needs hosts: (for one machine use `tether run`)\n";
    return 2;
  }
  auto lo = launcher_options<DeployOptions, launch::DeployOptions>(o, self_exe, resolved);
  lo.inputs = inputs;
  lo.secured = !d.dds.security_dir.empty();
  lo.quiet = o.quiet;
  try {
    return launch::run_deploy(d, lo);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

int run_component(const ComponentOptions& o) {
  runtime::Deployment d;
  const std::vector<std::string> own{o.name};
  if (!load(o.deployment, o.overrides, d, nullptr, nullptr, &own)) return 2;
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  try {
    auto app = dds::make_participant(d, o.name, o.run_dir);
    return app->run();
  } catch (const std::exception& e) {
    std::cerr << "error: " << o.name << ": " << e.what() << "\n";
    return 1;
  }
}

}  // namespace tether::cli
