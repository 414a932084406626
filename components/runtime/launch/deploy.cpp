#include "runtime/launch/deploy.h"

#include <spdlog/spdlog.h>
#include <sys/prctl.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "runtime/launch/gather.h"
#include "runtime/launch/host_keys.h"
#include "runtime/launch/host_members.h"
#include "runtime/launch/run_lifecycle.h"
#include "runtime/launch/run_outputs.h"
#include "runtime/record/run_folder.h"

namespace tether::launch {
namespace fs = std::filesystem;
namespace {

void write_resolved(const runtime::RunFolder& folder, const runtime::Deployment& d,
                    const DeployOptions& o) {
  fs::create_directories(folder.file("logs"));
  fs::create_directories(folder.file("hosts"));
  std::ofstream y(folder.file("deployment.resolved.yaml"));
  y << "# " << d.name << ": as run by `tether deploy`, with every --set applied.\n"
    << o.resolved_yaml << "\n";
  runtime::copy_inputs(folder, o.inputs);
}

// Each host's part is written under /tmp there, in a folder named after this run and host.
std::vector<HostPart> host_parts(const runtime::Deployment& d, const runtime::RunFolder& folder) {
  const std::string run_id =
      fs::path(folder.final_path()).filename().string() + "-" + std::to_string(getpid());
  std::vector<HostPart> parts;
  for (const runtime::Host& h : d.topology.hosts) {
    parts.push_back(
        {&h, folder.file("logs/host-" + h.name + ".log"), "/tmp/tether-" + run_id + "-" + h.name});
  }
  return parts;
}

// Every host whose launch ran (it said UP), or that got keys, leaves nothing there: its part
// is copied back when it finished (said DONE), and its folder is removed either way.
std::vector<std::string> gather(const runtime::Deployment& d, const std::vector<HostPart>& parts,
                                const Lifecycle& run, const runtime::RunFolder* folder,
                                std::size_t keyed) {
  std::vector<std::string> failures;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const Member& m = run.members()[i];
    if (!m.up && i >= keyed) continue;
    if (folder && m.done) {
      const std::string f = fetch_part(d, parts[i], *folder);
      if (!f.empty()) failures.push_back(f);
    }
    const std::string f = remove_part(parts[i]);
    if (!f.empty()) failures.push_back(f);
  }
  return failures;
}

int refused(const runtime::Deployment& d, const std::vector<std::string>& failures) {
  for (const auto& f : failures) std::cerr << "error: " << d.source_path << ": " << f << "\n";
  std::cerr << "error: every host was stopped; nothing was kept\n";
  return 1;
}

}  // namespace

int run_deploy(const runtime::Deployment& d, const DeployOptions& o) {
  auto log = spdlog::get("deploy");
  install_stop_signals();
  // What a host's launch started outlives it if the launch is killed (its components then
  // stop on their own, PR_SET_PDEATHSIG): they become ours to wait for (process_set.h).
  prctl(PR_SET_CHILD_SUBREAPER, 1);

  runtime::RunFolder folder(o.out.empty() ? runtime::RunFolder::default_path(d.name) : o.out);
  write_resolved(folder, d, o);
  const std::string deployment = fs::absolute(o.deployment).string();
  const std::vector<HostPart> parts = host_parts(d, folder);

  LogTail tail;
  const LifecyclePolicy policy = host_policy(d, o);
  HostKind kind(d, parts, policy.ready_bound_s);
  Lifecycle run(kind, policy, tail, nullptr, log);
  for (const HostPart& p : parts) {
    run.add(host_process(o, p, deployment));
    tail.follow(p.log_path, p.host->name + " | ");
  }
  if (log) {
    log->info("{}: starting {} hosts ({} discovery)", d.name, parts.size(),
              runtime::mode_name(d.topology.discovery.mode));
  }
  const auto wall_start = std::chrono::steady_clock::now();
  // Keys first, host by host; a failure removes what went out and starts nothing.
  std::size_t keyed = 0;  // the first `keyed` hosts got keys
  for (; o.secured && keyed < parts.size(); ++keyed) {
    const std::string f = push_keys(d, parts[keyed]);
    if (f.empty()) continue;
    gather(d, parts, run, nullptr, keyed + 1);
    return refused(d, {f});
  }
  if (!run.start()) {
    gather(d, parts, run, nullptr, keyed);
    return refused(d, run.failures());
  }
  if (log) log->info("{}: {} hosts running for {} s", d.name, parts.size(), d.duration_s);
  run.run({});

  RunEnd end = run_end(run, 0.0);
  for (auto& f : gather(d, parts, run, &folder, keyed)) end.failures.push_back(std::move(f));
  end.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return write_deploy_run(d, folder, parts, std::move(end), o.quiet);
}

}  // namespace tether::launch
