// The life of a distributed run, shared by `run`/`launch` (the members are component
// processes) and `deploy` (the members are the `tether launch` processes of hosts):
//
//   Starting       the members start (one first when it hosts the discovery server, the
//                  others on its SERVER_UP)
//   Discovering    until every member says READY, bounded
//   AwaitingStart  (launch only) READY to deploy, until its START, bounded
//   Running        START on one epoch; hooks, deaths (restarted or fatal), divergence, stop
//                  requests and the end-of-run bound
//   Stopping       every member asked to stop, until each has exited
//   Stopped        every process reaped; what to keep is the caller's (gathering)
//
// A failure before Running refuses the run (Refused): every member is stopped and nothing is
// kept. What differs between the kinds of member, the words a user reads and how one is
// asked to stop, is a MemberKind.
#pragma once

#include <spdlog/spdlog.h>

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "runtime/launch/launcher.h"
#include "runtime/launch/process_set.h"
#include "runtime/launch/protocol.h"
#include "runtime/launch/upstream.h"

namespace tether::launch {

enum class Phase {
  kStarting,
  kDiscovering,
  kAwaitingStart,
  kRunning,
  kStopping,
  kStopped,
  kRefused
};

// One process the run drives, and what it has said.
struct Member {
  ChildProcess* process = nullptr;
  bool up = false;      // UP (a launch: its runner worked)
  bool ready = false;   // READY
  bool done = false;    // DONE: its files are written
  bool ended = false;   // its exit has been handled
  bool silent = false;  // said no UP within the bound (reported)
  const std::string& name() const { return process->name(); }
};

class MemberKind {
 public:
  virtual ~MemberKind() = default;
  // What a user reads; each names the member (a component, or a host).
  virtual std::string start_error(const Member& m, const std::string& why) const = 0;
  virtual std::string failed(const Member& m, const std::string& what) const = 0;
  // Whether a member's FAILED text says its discovery did not complete.
  virtual bool discovery_failure(const std::string& text) const = 0;
  virtual const char* members() const = 0;  // "components", "hosts": in log lines
  virtual std::string ended_early(const Member& m, Phase p) const = 0;  // before Running
  virtual std::string never_answered(const Member& m) const = 0;        // no UP in time
  virtual std::string not_ready(const std::vector<const Member*>& missing) const = 0;
  // It exited while running or stopping: the failure, or "" when that exit is none.
  virtual std::string ended(const Member& m, Phase p, double t) const = 0;
  virtual std::string overran(int allowance_s) const = 0;
  virtual std::string where(const Member& m) const = 0;  // in a log line, after the time
  // Asks it to stop (it finishes its tick and writes its files).
  virtual void stop(Member& m) const = 0;
  // What the members need before they start (a discovery server), and its health later.
  virtual std::string before_start() { return ""; }
  virtual std::string check() { return ""; }
};

// The bounds and reactions of a run, as data: what `run_distributed` and `run_deploy` differ in.
struct LifecyclePolicy {
  std::string run_name;  // the deployment's, in log lines
  double duration_s = 0.0;
  double ready_bound_s = 0.0;     // every member READY, from the start
  double up_bound_s = 0.0;        // every member UP, from the start (0: members say no UP)
  double start_bound_s = 0.0;     // the upstream's START, after READY
  std::string first;              // starts alone; the others on SERVER_UP (empty: all at once)
  double epoch_lead_s = 0.2;      // the epoch this far ahead, so every member waits on it
  bool wall_clock_epoch = false;  // START carries CLOCK_REALTIME (to hosts)
  double end_allowance_s = 0.0;   // after the duration, before the run counts as overrun
  int run_poll_ms = 20;
  int death_grace_ms = 0;        // after a death, before the others are stopped
  double refused_grace_s = 2.0;  // SIGTERM to SIGKILL, when the run never started
  double final_grace_s = 3.0;    // the same, at its end
  bool restart = false;          // a member that dies is started again
  bool interrupt_fails = false;  // Ctrl-C fails the run, or only stops it
  bool log_failures = false;     // each failure as an error line when it happens
  std::string stop_note;         // a warning line when the members are asked to stop
  // Times every member is started when the first failure is a discovery that did not
  // complete (MemberKind::discovery_failure): 1 tries once.
  int discovery_attempts = 1;
};

class Lifecycle {
 public:
  Lifecycle(MemberKind& kind, LifecyclePolicy policy, LogTail& tail, Upstream* upstream,
            std::shared_ptr<spdlog::logger> log);
  void add(std::unique_ptr<ChildProcess> p);

  // Starting to Running; false when refused (failures() says why, every member is stopped).
  bool start();
  // Running to Stopped.
  void run(const LaunchHooks& hooks);

  Phase phase() const { return phase_; }
  const std::vector<std::string>& failures() const { return failures_; }
  bool diverged() const { return diverged_; }
  double diverged_at_s() const { return diverged_at_s_; }
  std::int64_t epoch_ns() const { return epoch_ns_; }  // on this host's CLOCK_MONOTONIC
  const std::vector<Member>& members() const { return members_; }

 private:
  struct Line {
    Member* member;
    protocol::Message message;
  };
  class Control;
  std::vector<Line> poll(int ms);
  bool upstream_stops() const;
  void fail(std::string what);
  void start_members(bool first_only);
  void discover();
  bool again_after_discovery(int attempt);
  void on_discovery_message(Member& m, const protocol::Message& msg);
  void check_early_exits();
  void report_silent_members();
  void await_start();
  void refuse();
  void begin();
  void on_running_message(Member& m, const protocol::Message& msg);
  void check_exits();
  bool restart(Member& m, const std::string& what);
  void record(const std::string& what, bool grace);
  void stop_members();
  void finish();
  bool all(bool Member::*flag) const;
  double since_epoch_s() const;

  MemberKind& kind_;
  LifecyclePolicy policy_;
  LogTail& tail_;
  Upstream* upstream_;
  std::shared_ptr<spdlog::logger> log_;
  Children procs_;
  std::vector<Member> members_;
  std::vector<protocol::Message> from_upstream_;  // of the last poll
  Phase phase_ = Phase::kStarting;
  std::vector<std::string> failures_;
  std::string discovery_failure_;  // the first failure, when it was a discovery
  bool rest_started_ = false;
  std::int64_t epoch_ns_ = 0;
  std::int64_t sent_epoch_ns_ = 0;  // as sent to the members (wall clock to hosts)
  std::int64_t stop_at_ns_ = 0;     // a death's grace: stop the others then
  bool diverged_ = false;
  double diverged_at_s_ = 0.0;
};

}  // namespace tether::launch
