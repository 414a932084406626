// One component instance's process: one participant, one application object with run() and
// stop(). It speaks a line protocol with the launcher on stdin/stdout:
//   -> READY          every endpoint it needs has matched (bounded by the discovery timeout)
//   <- START <ns>     the common epoch on CLOCK_MONOTONIC; tick k is at epoch + k period
//   <- MUTE <s>       (a soak's fault) publish nothing for s seconds, stay alive
//   -> DIVERGED <t>   a signal left its bounds; the launcher stops the run
//   -> DONE           the run's duration is over and its files are written
// SIGINT/SIGTERM call request_stop(): the loop ends at the next tick, files are written and the
// participant is deleted cleanly (peers see it leave at once; nothing stays in /dev/shm).
//
// What the two kinds of process share lives here: the loop, health, the stats file. The
// component host (component_host.h) steps a component; the relay host (relay_host.h) moves
// samples through delay channels.
#pragma once

#include <spdlog/spdlog.h>

#include <atomic>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "runtime/config/deployment.h"
#include "runtime/dds/dds_context.h"
#include "runtime/dds/endpoints.h"
#include "runtime/dds/periodic_loop.h"
#include "runtime/dds/table_last_row.h"
#include "runtime/graph/graph.h"
#include "runtime/launch/protocol.h"
#include "tetherPubSubTypes.h"

namespace tether::dds {

using HealthWriter = Writer<tether_msgs::ComponentHealth, tether_msgs::ComponentHealthPubSubType>;
using HealthReader = Reader<tether_msgs::ComponentHealth, tether_msgs::ComponentHealthPubSubType>;

enum class HealthState : std::uint8_t {
  kStarting = 0,
  kReady = 1,
  kRunning = 2,
  kSafe = 3,
  kStopped = 4
};

// The profiles and network of one instance's participant (its host's, when hosts are
// declared), with its DDS Security properties when `dds.security` is set; `instance` may
// also be an observer (kMonitorParticipant, kSoakParticipant); empty: the deployment-wide
// profiles, for checking the profile file.
DdsProfiles profiles_of(const runtime::Deployment& d, const std::string& instance = "");

// The topic an instance publishes its signals on, for the monitor (its `topics.signals`, or
// tether/signals/<instance>), and a relay its forwarding stamps (`topics.stamps`).
std::string signals_topic(const runtime::InstanceSpec& instance);
std::string stamps_topic(const runtime::InstanceSpec& instance);

class ParticipantApp {
 public:
  ParticipantApp(const runtime::Deployment& d, const std::string& instance, std::string run_dir);
  virtual ~ParticipantApp() = default;
  ParticipantApp(const ParticipantApp&) = delete;
  ParticipantApp& operator=(const ParticipantApp&) = delete;

  int run();
  static void request_stop() { stop_.store(true); }

 protected:
  DdsContext& ctx() { return *ctx_; }
  const runtime::Deployment& deployment() const { return d_; }
  runtime::Graph& graph() { return graph_; }
  runtime::GraphNode& node() { return graph_.nodes()[index_]; }
  const runtime::GraphNode& node() const { return graph_.nodes()[index_]; }
  std::size_t index() const { return index_; }
  const std::string& name() const { return name_; }
  spdlog::logger& log() { return *log_; }
  // Seconds since the run's epoch on this host's clock, now (not the tick's nominal time).
  double clock_s() const { return static_cast<double>(monotonic_ns() - epoch_ns_) * 1e-9; }
  void say(const launch::protocol::Message& m);  // one protocol line to the launcher
  // What an earlier incarnation of this instance last recorded (found = false on a first
  // start): a restarted process resumes from it and records from the tick after it.
  const LastRow& earlier() const { return earlier_; }
  long first_row() const { return earlier_.found ? earlier_.k + 1 : 0; }

  virtual bool is_safe() const { return false; }
  // Fraction of a period after the epoch at which this process ticks.
  virtual double phase() const { return node().phase; }
  virtual double period_s() const { return d_.period_s; }
  virtual long ticks() const;
  virtual bool matched() const = 0;
  // What is not matched yet, for the error when discovery gives up ("" when not known).
  virtual std::string unmatched() const { return ""; }
  virtual void tick(long k, double t) = 0;
  // Before the first tick of a process that joins a running run at tick k > 0 (a restart).
  virtual void on_join(long /*k*/) {}
  // `run --lockstep` (deployment key lockstep): before tick 0, what the lockstep simulator's
  // initial_outputs() does; then each tick once the inputs it needs have come, in the
  // simulator's order. False: a peer never sent them (the run is given up, named).
  virtual bool lockstep_begin() = 0;
  virtual bool lockstep_tick(long k, double t) = 0;
  // After the loop: write <run_dir>/<name>.csv; add the instance's own stats to `stats`.
  virtual void finish(const std::string& csv_path, nlohmann::ordered_json& stats) = 0;

  void publish_health(HealthState s, double t);
  void watch_transit(const std::string& role, const TransitStats& t) {
    transits_.emplace_back(role, &t);
  }
  void count_in(std::uint64_t n = 1) { samples_in_ += n; }
  void count_out(std::uint64_t n = 1) { samples_out_ += n; }
  std::uint64_t deadline_misses_ = 0;  // derived classes add their readers' counts at the end
  std::uint64_t liveliness_lost_ = 0;
  std::uint64_t safe_episodes_ = 0;
  double max_input_age_s_ = 0.0;
  // Whether the tick being run began within a period of its deadline (not a catch-up after
  // this process was held off the CPU): fw::Safety::update's on_time.
  bool tick_on_time_ = true;

 private:
  bool wait_for_start(std::int64_t& epoch_ns);
  bool discover();
  void loop();
  void loop_lockstep();
  bool keep_pace(long k);
  void find_consumers();
  void write_stats(long k);

  static std::atomic<bool> stop_;
  const runtime::Deployment& d_;
  std::string name_;
  std::string run_dir_;
  runtime::Graph graph_;
  std::size_t index_;
  std::shared_ptr<spdlog::logger> log_;
  LastRow earlier_;
  std::unique_ptr<DdsContext> ctx_;
  std::unique_ptr<HealthWriter> health_;
  tether_msgs::ComponentHealth health_msg_;
  std::uint64_t samples_in_ = 0;
  std::uint64_t samples_out_ = 0;
  std::uint64_t loop_missed_ = 0;
  double loop_max_late_ms_ = 0.0;
  bool sched_fifo_ = false;  // the loop's thread runs under SCHED_FIFO (dds.realtime_priority)
  std::vector<std::pair<std::string, const TransitStats*>> transits_;
  std::int64_t epoch_ns_ = 0;
  long last_k_ = 0;
  // Lockstep: the instances that read what this one writes (a relay for what goes through
  // one), and the newest tick time each said in its health.
  std::unique_ptr<HealthReader> pace_;
  std::vector<std::pair<std::string, double>> consumers_;
};

// The application object of one instance: a relay host for a relay, a component host for
// any other. Throws DeploymentError for an instance the deployment does not have.
std::unique_ptr<ParticipantApp> make_participant(const runtime::Deployment& d,
                                                 const std::string& instance,
                                                 const std::string& run_dir);

}  // namespace tether::dds
