#include "runtime/launch/host_members.h"

#include "runtime/launch/component_stats.h"
#include "runtime/launch/host_keys.h"
#include "runtime/launch/launcher.h"

namespace tether::launch {

const HostPart& HostKind::part(const Member& m) const {
  for (const HostPart& p : parts_) {
    if (p.host->name == m.name()) return p;
  }
  return parts_.front();
}

std::string HostKind::start_error(const Member& m, const std::string& why) const {
  return "host " + m.name() + ": " + why;
}

std::string HostKind::failed(const Member& m, const std::string& what) const {
  return "host " + m.name() + ": " + what;
}

bool HostKind::discovery_failure(const std::string& text) const {
  const std::string said =
      ": " + protocol::format(protocol::failed(protocol::kDiscoveryIncomplete)) + " (host ";
  return text.find(said) != std::string::npos;
}

std::string HostKind::ended_early(const Member& m, Phase) const {
  const HostPart& p = part(m);
  return "host " + m.name() + ": its runner '" + p.host->runner_text + "' ended (" +
         m.process->how_it_ended() + ") before the host was ready: " + tail_of(p.log_path, 3);
}

std::string HostKind::never_answered(const Member& m) const {
  return "host " + m.name() + " never came up: no answer through its runner '" +
         part(m).host->runner_text + "' within " +
         std::to_string(static_cast<int>(d_.dds.discovery_timeout_s)) +
         " s (dds.discovery_timeout_s)";
}

std::string HostKind::not_ready(const std::vector<const Member*>& missing) const {
  std::string names;
  for (const Member* m : missing) names += (names.empty() ? "" : ", ") + m->name();
  return "host " + names + " never came up: not ready within " +
         std::to_string(static_cast<int>(ready_bound_s_)) + " s";
}

// A launch that said DONE has reported its failures itself (FAILED); one stopped by deploy
// ends as it may.
std::string HostKind::ended(const Member& m, Phase p, double) const {
  if (m.done || m.process->clean_exit() || p != Phase::kRunning) return "";
  return "host " + m.name() + ": launch ended (" + m.process->how_it_ended() +
         ") before it was done";
}

std::string HostKind::overran(int allowance_s) const {
  return "the run did not finish within its duration + " + std::to_string(allowance_s) +
         " s (stopping, writing the tables and gathering them)";
}

std::string HostKind::where(const Member& m) const {
  return " on host " + m.name();
}

void HostKind::stop(Member& m) const {
  m.process->send(protocol::format(protocol::stop()));
  m.process->close_stdin();
}

LifecyclePolicy host_policy(const runtime::Deployment& d, const DeployOptions&) {
  LifecyclePolicy p;
  p.run_name = d.name;
  p.duration_s = d.duration_s;
  p.ready_bound_s = d.dds.discovery_timeout_s + 15.0;
  p.up_bound_s = d.dds.discovery_timeout_s;
  // Clients that start before their discovery server never find each other (Fast DDS 2.9).
  if (d.topology.discovery.mode == runtime::DiscoveryMode::kServer) {
    p.first = d.topology.discovery.server_host;
  }
  p.epoch_lead_s = 0.5;  // far enough ahead for the line to reach every host
  p.wall_clock_epoch = true;
  p.end_allowance_s = 15.0 + finish_allowance_s(d);
  p.run_poll_ms = 20;
  p.refused_grace_s = 5.0;
  p.final_grace_s = 5.0;
  p.restart = false;  // each launch restarts its own components (--restart is passed on)
  p.interrupt_fails = true;
  p.stop_note = "stopping every host";
  p.discovery_attempts = d.dds.security_dir.empty() ? 1 : d.dds.security_discovery_attempts;
  return p;
}

std::unique_ptr<ChildProcess> host_process(const DeployOptions& o, const HostPart& part,
                                           const std::string& deployment) {
  const runtime::Host& h = *part.host;
  std::vector<std::string> argv = h.runner;
  for (const std::string& a :
       {h.tether.empty() ? o.self_exe : h.tether, std::string("launch"), deployment,
        std::string("--host"), h.name, std::string("--out"), part.remote_part()}) {
    argv.push_back(a);
  }
  if (o.restart) argv.push_back("--restart");
  for (const auto& s : o.overrides) {
    argv.push_back("--set");
    argv.push_back(s);
  }
  if (o.secured) {  // its own keys, copied there by push_keys (last: it wins)
    argv.push_back("--set");
    argv.push_back("dds.security.dir=" + remote_keys(part));
  }
  auto p = std::make_unique<ChildProcess>(h.name, argv, part.log_path);
  p->set_own_group();
  return p;
}

}  // namespace tether::launch
