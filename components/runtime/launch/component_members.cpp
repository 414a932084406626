#include "runtime/launch/component_members.h"

#include <signal.h>

namespace tether::launch {

std::string ComponentKind::start_error(const Member&, const std::string& why) const {
  return why;
}

std::string ComponentKind::failed(const Member& m, const std::string& what) const {
  return m.name() + ": " + protocol::format(protocol::failed(what));
}

std::string ComponentKind::ended_early(const Member& m, Phase p) const {
  return m.name() +
         (p == Phase::kDiscovering ? " exited during discovery (" : " exited before the start (") +
         m.process->how_it_ended() + ")";
}

std::string ComponentKind::never_answered(const Member& m) const {
  return m.name() + " never answered";  // components say no UP: the policy asks for none
}

std::string ComponentKind::not_ready(const std::vector<const Member*>&) const {
  return "discovery did not complete";
}

std::string ComponentKind::ended(const Member& m, Phase, double t) const {
  if (m.process->clean_exit()) return "";
  return m.name() + " (pid " + std::to_string(m.process->pid()) +
         ") died at t = " + std::to_string(t) + " s: " + m.process->how_it_ended();
}

std::string ComponentKind::overran(int allowance_s) const {
  return "the run did not finish within its duration + " + std::to_string(allowance_s) +
         " s (stopping and writing the tables)";
}

std::string ComponentKind::where(const Member&) const {
  return "";
}

void ComponentKind::stop(Member& m) const {
  m.process->signal(SIGTERM);
}

std::string ComponentKind::before_start() {
  return server_ ? server_->start() : "";
}

std::string ComponentKind::check() {
  return server_ ? server_->check() : "";
}

LifecyclePolicy component_policy(const runtime::Deployment& d, const LaunchOptions& o) {
  LifecyclePolicy p;
  p.run_name = d.name;
  p.duration_s = d.duration_s;
  p.ready_bound_s = d.dds.discovery_timeout_s + 5.0;
  p.start_bound_s = d.dds.discovery_timeout_s + 30.0;
  p.epoch_lead_s = 0.2;
  p.end_allowance_s = finish_allowance_s(d);
  p.run_poll_ms = 5;  // the hooks' pace
  p.death_grace_ms = 200;
  p.refused_grace_s = 2.0;
  p.final_grace_s = 3.0;
  p.restart = o.restart;
  p.log_failures = true;
  // Under deploy (a host's launch) the deploy starts every host again instead.
  const bool secured = !d.dds.security_dir.empty();
  p.discovery_attempts = secured && o.host.empty() ? d.dds.security_discovery_attempts : 1;
  return p;
}

std::unique_ptr<ChildProcess> component_process(const LaunchOptions& o, const std::string& name,
                                                const std::string& run_dir,
                                                const std::string& log_path) {
  std::vector<std::string> argv = {o.self_exe,   "component", name,   "--deployment",
                                   o.deployment, "--run-dir", run_dir};
  for (const auto& s : o.overrides) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  return std::make_unique<ChildProcess>(name, argv, log_path);
}

}  // namespace tether::launch
