#include "runtime/dds/participant_app.h"

#include <algorithm>

#include <pthread.h>
#include <sched.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <thread>

#include "runtime/dds/security_access.h"
#include "runtime/dds/table.h"
#include "runtime/dds/wire.h"
#include "runtime/launch/protocol.h"

namespace tether::dds {

std::atomic<bool> ParticipantApp::stop_{false};

DdsProfiles profiles_of(const runtime::Deployment& d, const std::string& instance) {
  DdsProfiles p;
  p.qos_file = d.dds.qos_file;
  p.participant_profile = d.dds.participant_profile;
  p.periodic_profile = d.dds.periodic_profile;
  p.delayed_profile = d.dds.delayed_profile;
  p.event_profile = d.dds.event_profile;
  if (d.lockstep) p.lockstep_profile = d.dds.lockstep_profile;
  p.domain = d.dds.domain;
  p.interface_address = d.dds.interface_address;
  if (!instance.empty()) p.properties = security_properties(d, instance);
  const runtime::Topology& t = d.topology;
  const runtime::Host* h = instance.empty() ? nullptr : t.host_of(instance);
  if (!h) return p;
  p.interface_address = h->address;
  switch (t.discovery.mode) {
    case runtime::DiscoveryMode::kMulticast:
      p.discovery = DdsProfiles::Discovery::kMulticast;
      break;
    case runtime::DiscoveryMode::kPeers:
      p.discovery = DdsProfiles::Discovery::kPeers;
      for (const auto& x : t.hosts) p.peers.push_back(x.address);
      break;
    case runtime::DiscoveryMode::kServer:
      p.discovery = DdsProfiles::Discovery::kClient;
      p.server_address = t.find(t.discovery.server_host)->address;
      p.server_port = t.discovery.server_port;
      break;
  }
  return p;
}

std::string signals_topic(const runtime::InstanceSpec& instance) {
  const auto it = instance.topics.find("signals");
  return it != instance.topics.end() ? it->second : "tether/signals/" + instance.name;
}

std::string stamps_topic(const runtime::InstanceSpec& instance) {
  const auto it = instance.topics.find("stamps");
  return it != instance.topics.end() ? it->second : "tether/" + instance.name + "/stamps";
}

namespace {

// The network namespace this process runs in, as the kernel names it ("net:[4026531840]"):
// under `deploy` with netns runners it shows which host a component really ran on.
std::string network_namespace() {
  char buf[64] = {};
  const ssize_t n = readlink("/proc/self/ns/net", buf, sizeof buf - 1);
  return n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : "";
}

std::shared_ptr<spdlog::logger> logger_for(const std::string& name) {
  auto log = spdlog::get(name);
  if (!log) log = spdlog::stderr_color_mt(name);
  log->set_pattern("[%n] %l: %v");
  return log;
}

}  // namespace

ParticipantApp::ParticipantApp(const runtime::Deployment& d, const std::string& instance,
                               std::string run_dir)
    : d_(d),
      name_(instance),
      run_dir_(std::move(run_dir)),
      graph_(d, instance),
      index_(graph_.index(instance)),
      log_(logger_for(instance)) {
  // Tables survive a kill -9 in a tmpfs mapping (table.h), in the spool folder of the
  // launcher that started us; without one (no such folder) they stay in plain memory.
  Table::backing_prefix() =
      table_spool_dir(getppid()) + "/." + name_ + "." + std::to_string(getpid());
  earlier_ = last_recorded_row(table_spool_dir(getppid()), name_, getpid());
  // Before the participant exists, so Fast DDS's receive and event threads inherit it: the
  // data path runs through them, and a descheduled receive thread stalls a loop as surely as
  // a descheduled loop.
  if (d.dds.realtime_priority > 0) {
    sched_param sp{};
    sp.sched_priority = d.dds.realtime_priority;
    const int rc = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    sched_fifo_ = rc == 0;
    if (rc != 0) {
      log_->warn("SCHED_FIFO {} refused ({}); running at normal priority", d.dds.realtime_priority,
                 std::strerror(rc));
    }
  }
  ctx_ = std::make_unique<DdsContext>(profiles_of(d, name_), "tether/" + name_);
  health_ = std::make_unique<HealthWriter>(*ctx_, d.dds.topic("health"), d.dds.event_profile);
  health_msg_.name(name_);
  if (d.lockstep) find_consumers();
}

// Lockstep pacing (keep_pace): who reads what this instance writes, and their health.
void ParticipantApp::find_consumers() {
  for (const runtime::GraphEdge& e : graph_.edges()) {
    constexpr std::size_t kNone = runtime::GraphEdge::kNone;
    std::size_t reader = kNone;
    if (e.from == index_) reader = e.relay != kNone ? e.relay : e.to;  // through a relay: it
    if (e.relay == index_) reader = e.to;                              // a relay's channel
    if (reader == kNone) continue;
    const std::string& who = graph_.nodes()[reader].name();
    const bool known = std::any_of(consumers_.begin(), consumers_.end(),
                                   [&who](const auto& c) { return c.first == who; });
    if (!known) consumers_.emplace_back(who, -1.0);
  }
  pace_ = std::make_unique<HealthReader>(*ctx_, d_.dds.topic("health"), d_.dds.event_profile);
}

long ParticipantApp::ticks() const {
  return static_cast<long>(std::llround(d_.duration_s / period_s()));
}

void ParticipantApp::say(const launch::protocol::Message& m) {
  // stdout is the protocol channel: one line, flushed at once.
  std::fprintf(stdout, "%s\n", launch::protocol::format(m).c_str());
  std::fflush(stdout);
}

void ParticipantApp::publish_health(HealthState s, double t) {
  health_msg_.state(static_cast<std::uint8_t>(s));
  // Live: every reader's count so far (the derived classes add theirs only at the end).
  std::uint64_t misses = 0;
  for (const auto& r : reader_registry()) misses += r.second->deadline_misses.load();
  health_msg_.deadline_misses(std::max(deadline_misses_, misses));
  health_msg_.liveliness_lost(liveliness_lost_);
  health_msg_.safe_episodes(safe_episodes_);
  health_msg_.samples_in(samples_in_);
  health_msg_.samples_out(samples_out_);
  health_msg_.max_input_age_ms(max_input_age_s_ * 1e3);
  health_msg_.stamp(t);
  health_->write(health_msg_);
}

bool ParticipantApp::wait_for_start(std::int64_t& epoch_ns) {
  namespace protocol = launch::protocol;
  std::string line;
  while (std::getline(std::cin, line)) {
    const auto m = protocol::parse(line);
    if (m && m->word == protocol::Word::kStart) {
      epoch_ns = m->epoch_ns;
      return true;
    }
    if (m && m->word == protocol::Word::kStop) return false;
  }
  return false;  // the launcher went away
}

bool ParticipantApp::discover() {
  // Bounded, polled at 10 ms (a match is an event we could wait on, but across several
  // endpoints a poll is simpler and the bound is what matters).
  const std::int64_t give_up =
      monotonic_ns() + static_cast<std::int64_t>(d_.dds.discovery_timeout_s * 1e9);
  while (!matched()) {
    if (stop_.load()) return false;
    if (monotonic_ns() > give_up) {
      log_->error("discovery incomplete after {:.1f} s{}", d_.dds.discovery_timeout_s,
                  unmatched().empty() ? "" : ": nothing matched on " + unmatched());
      say(launch::protocol::failed(launch::protocol::kDiscoveryIncomplete));
      return false;
    }
    usleep(10'000);
  }
  return true;
}

namespace {
// How far ahead of its slowest consumer a lockstep process may run, in ticks: a source (the
// operator, the wall) would otherwise race through the run and fill its readers' histories
// (4096 samples, qos/tether.xml), after which reliable repair paces every sample at the
// heartbeat. Well inside that history, and ten health messages deep.
constexpr long kLockstepAhead = 1000;
}  // namespace

// Waits (bounded) until every consumer said in its health that it reached tick
// k - kLockstepAhead. Pacing only: what a step computes does not depend on it.
bool ParticipantApp::keep_pace(long k) {
  if (consumers_.empty() || k <= kLockstepAhead) return true;
  const double want = static_cast<double>(k - kLockstepAhead) * d_.period_s;
  const std::int64_t give_up = monotonic_ns() + static_cast<std::int64_t>(kLockstepWait_s * 1e9);
  for (;;) {
    pace_->take_each([this](const tether_msgs::ComponentHealth& h) {
      for (auto& [name, t] : consumers_) {
        if (h.name() == name) t = std::max(t, h.stamp());
      }
    });
    bool behind = false;
    for (const auto& [name, t] : consumers_) behind = behind || t < want;
    if (!behind) return true;
    const std::int64_t left = give_up - monotonic_ns();
    if (left <= 0 || !pace_->wait_for_data(static_cast<double>(left) * 1e-9)) {
      log_->error("lockstep: a consumer did not reach t = {:.3f} s within {:.0f} s", want,
                  kLockstepWait_s);
      return false;
    }
  }
}

// No clock: tick k runs as soon as its inputs came, so the run records what `tether sim`
// records whatever the machine's load. Health still goes out every 100 ticks.
void ParticipantApp::loop_lockstep() {
  const long n = ticks();
  const long health_every = std::max<long>(1, static_cast<long>(0.1 / d_.period_s));
  long k = 0;
  bool ok = lockstep_begin();
  for (; ok && k <= n && !stop_.load(); ++k) {
    const double t = static_cast<double>(k) * d_.period_s;
    ok = (k % health_every != 0 || keep_pace(k)) && lockstep_tick(k, t);
    if (ok && k % health_every == 0) publish_health(HealthState::kRunning, t);
  }
  if (!ok)
    say(launch::protocol::failed("lockstep: an input's tick " + std::to_string(k - 1) +
                                 " never came (see the log)"));
  last_k_ = k;
}

void ParticipantApp::loop() {
  if (d_.lockstep) {
    loop_lockstep();
    return;
  }
  set_minimal_timer_slack();
  const auto period_ns = static_cast<std::int64_t>(std::llround(period_s() * 1e9));
  PeriodicLoop loop(
      epoch_ns_ + static_cast<std::int64_t>(std::llround(phase() * d_.period_s * 1e9)), period_ns);
  const long n = ticks();
  const long health_every = std::max<long>(1, static_cast<long>(0.1 / period_s()));
  // A component restarted mid-run joins at the current tick instead of replaying the past.
  const std::int64_t since = monotonic_ns() - loop.epoch_ns();
  long k = since > 0 ? static_cast<long>(since / period_ns) + 1 : 0;
  if (k > 0) {
    log_->info("joining the run at tick {}", k);
    on_join(k);
  }
  bool was_safe = false;
  for (; k <= n && !stop_.load(); ++k) {
    tick_on_time_ = loop.wait(k) <= period_ns;
    const double t = static_cast<double>(k) * period_s();
    tick(k, t);
    const bool safe = is_safe();
    if (safe != was_safe || k % health_every == 0) {
      publish_health(safe ? HealthState::kSafe : HealthState::kRunning, t);
      was_safe = safe;
    }
  }
  loop_missed_ = loop.missed();
  loop_max_late_ms_ = static_cast<double>(loop.max_late_ns()) * 1e-6;
  last_k_ = k;
}

void ParticipantApp::write_stats(long k) {
  // The readers' counts as the loop ended: writing the table takes tens of ms, while the
  // producers stop and every reader then counts a missed deadline each period.
  nlohmann::ordered_json dm = nlohmann::ordered_json::object();
  for (const auto& [topic, status] : reader_registry()) dm[topic] = status->deadline_misses.load();
  // The derived host next: it writes its table and adds its readers' counts to ours.
  nlohmann::ordered_json own;
  finish(run_dir_ + "/" + name_ + ".csv", own);
  nlohmann::ordered_json js;
  js["component"] = name_;
  js["kind"] = node().spec->kind;
  js["pid"] = getpid();
  js["ticks"] = k;
  js["completed"] = k > ticks();
  js["deadline_misses"] = deadline_misses_;
  js["liveliness_lost"] = liveliness_lost_;
  js["safe_episodes"] = safe_episodes_;
  js["samples_in"] = samples_in_;
  js["samples_out"] = samples_out_;
  js["max_input_age_ms"] = max_input_age_s_ * 1e3;
  js["loop_missed_periods"] = loop_missed_;
  js["loop_max_late_ms"] = loop_max_late_ms_;
  js["sched_fifo"] = sched_fifo_;
  js["netns"] = network_namespace();
  js["address"] = ctx_->profiles().interface_address;
  nlohmann::ordered_json& tr = js["transit"];
  tr = nlohmann::ordered_json::object();
  for (const auto& [role, t] : transits_) {
    tr[role] = {{"n", t->n},
                {"min_s", t->n ? t->min_s : 0.0},
                {"mean_s", t->n ? t->sum_s / static_cast<double>(t->n) : 0.0}};
  }
  js["topic_deadline_misses"] = std::move(dm);
  for (const auto& [key, value] : own.items()) js[key] = value;
  std::ofstream(run_dir_ + "/" + name_ + ".json") << js.dump(2) << "\n";
}

int ParticipantApp::run() {
  struct Shutdown {
    DdsContext& c;
    ~Shutdown() { c.shutdown(); }
  } shutdown{*ctx_};

  publish_health(HealthState::kStarting, 0.0);
  if (!discover()) return stop_.load() ? 3 : 4;
  publish_health(HealthState::kReady, 0.0);
  say(launch::protocol::ready());
  std::int64_t epoch = 0;
  if (!wait_for_start(epoch)) return 3;
  epoch_ns_ = epoch;
  // The launcher may send commands during the run (a soak's faults). A thread of its own
  // blocks on stdin, so the loop never reads a pipe; it ends with the process.
  std::thread([log = log_] {
    std::string line;
    while (std::getline(std::cin, line)) {
      const auto m = launch::protocol::parse(line);
      if (!m || m->word != launch::protocol::Word::kMute) continue;
      mute_until_ns().store(monotonic_ns() + static_cast<std::int64_t>(m->seconds * 1e9));
      log->warn("muted for {:.3f} s: publishing nothing, staying alive", m->seconds);
    }
  }).detach();
  loop();
  write_stats(last_k_);
  publish_health(HealthState::kStopped, static_cast<double>(last_k_) * period_s());
  // The last health sample says "stopped": let it reach its readers (the monitor among them)
  // before the participant goes, or they would see a clean exit as a lost component.
  health_->wait_acked(0.2);
  say(launch::protocol::done());
  return 0;
}

}  // namespace tether::dds
