// The members of `deploy`: one `tether launch FILE --host NAME` per host, started through
// the host's runner, asked to stop with STOP (and its stdin closed), each writing its part of
// the run folder on its host until deploy copies it back.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/config/deployment.h"
#include "runtime/launch/deploy.h"
#include "runtime/launch/run_lifecycle.h"

namespace tether::launch {

// A host of the run and where its part of the run folder is, here and there.
struct HostPart {
  const runtime::Host* host = nullptr;
  std::string log_path;    // here: its launch's output, logs/host-NAME.log
  std::string remote_dir;  // there: /tmp/tether-<run>-NAME, all of it removed at the end
  std::string remote_part() const { return remote_dir + "/part"; }  // its launch's --out
};

class HostKind final : public MemberKind {
 public:
  HostKind(const runtime::Deployment& d, const std::vector<HostPart>& parts, double ready_bound_s)
      : d_(d), parts_(parts), ready_bound_s_(ready_bound_s) {}
  std::string start_error(const Member& m, const std::string& why) const override;
  std::string failed(const Member& m, const std::string& what) const override;
  // A host's launch passes its first failure on: "<component>: FAILED discovery (host h)".
  bool discovery_failure(const std::string& text) const override;
  const char* members() const override { return "hosts"; }
  std::string ended_early(const Member& m, Phase p) const override;
  std::string never_answered(const Member& m) const override;
  std::string not_ready(const std::vector<const Member*>& missing) const override;
  std::string ended(const Member& m, Phase p, double t) const override;
  std::string overran(int allowance_s) const override;
  std::string where(const Member& m) const override;
  void stop(Member& m) const override;

 private:
  const HostPart& part(const Member& m) const;
  const runtime::Deployment& d_;
  const std::vector<HostPart>& parts_;
  double ready_bound_s_;
};

// Bounds of `deploy`: every host UP within dds.discovery_timeout_s and READY within + 15 s;
// the discovery server's host first; a wall-clock epoch 0.5 s ahead; the end within
// finish_allowance_s + 15 s (the gather through the runners too).
LifecyclePolicy host_policy(const runtime::Deployment& d, const DeployOptions& o);

// The host's runner, then `tether launch` with the deployment and overrides.
std::unique_ptr<ChildProcess> host_process(const DeployOptions& o, const HostPart& part,
                                           const std::string& deployment);

}  // namespace tether::launch
