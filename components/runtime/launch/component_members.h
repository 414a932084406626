// The members of `run` and `launch`: one `tether component NAME` process per component, in
// the run folder's logs/, stopped with SIGTERM (each finishes its tick and writes its files).
#pragma once

#include <memory>
#include <string>

#include "runtime/config/deployment.h"
#include "runtime/launch/discovery_server.h"
#include "runtime/launch/launcher.h"
#include "runtime/launch/run_lifecycle.h"

namespace tether::launch {

class ComponentKind final : public MemberKind {
 public:
  explicit ComponentKind(DiscoveryServer* server) : server_(server) {}
  std::string start_error(const Member& m, const std::string& why) const override;
  std::string failed(const Member& m, const std::string& what) const override;
  bool discovery_failure(const std::string& text) const override {
    return text == protocol::kDiscoveryIncomplete;
  }
  const char* members() const override { return "components"; }
  std::string ended_early(const Member& m, Phase p) const override;
  std::string never_answered(const Member& m) const override;
  std::string not_ready(const std::vector<const Member*>& missing) const override;
  std::string ended(const Member& m, Phase p, double t) const override;
  std::string overran(int allowance_s) const override;
  std::string where(const Member& m) const override;
  void stop(Member& m) const override;
  std::string before_start() override;
  std::string check() override;

 private:
  DiscoveryServer* server_;
};

// Bounds of `run` and `launch`: discovery within dds.discovery_timeout_s + 5 s; under deploy
// its START within + 30 s; the end within finish_allowance_s; a dead component restarted
// with --restart, or the others stopped 200 ms after it.
LifecyclePolicy component_policy(const runtime::Deployment& d, const LaunchOptions& o);

// `tether component NAME` with the launch's deployment and overrides.
std::unique_ptr<ChildProcess> component_process(const LaunchOptions& o, const std::string& name,
                                                const std::string& run_dir,
                                                const std::string& log_path);

}  // namespace tether::launch
