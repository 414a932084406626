#include "runtime/dds/component_host.h"

#include "runtime/dds/table_room.h"
#include "runtime/record/columns_meta.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace tether::dds {
namespace {

// How long a restarted component waits for the first sample of each direct input before its
// first tick (they come every period, so a period or two).
constexpr double kFirstSampleWait_s = 0.2;
const char* const kDiverged = "the loop diverged (a signal left its bounds)";

}  // namespace

ComponentHost::ComponentHost(const runtime::Deployment& d, const std::string& instance,
                             const std::string& run_dir)
    : ParticipantApp(d, instance, run_dir),
      component_(*node().component),
      setup_(*node().setup),
      health_in_(ctx(), d.dds.topic("health"), d.dds.event_profile),
      safety_(setup_.inputs(), graph().input_max_ages(index()), d.period_s, setup_.logger()),
      signals_out_(ctx(), signals_topic(*d.find(instance)), d.dds.periodic_profile),
      table_(table_columns(node()), ticks(), first_row()) {
  const auto& sigs = setup_.signals();
  for (std::size_t i = 0; i < sigs.size(); ++i) {
    if (sigs[i].format == fw::SignalFormat::kExact) table_.exact(2 + i);  // after k and t
  }
  // A lockstep run's recording is merged from these tables: every value exactly, so that it
  // is the simulator's to the bit.
  if (d.lockstep) table_.exact_all();
  connect();
  conditions_.resize(inputs_.size());
  frame_.values().resize(setup_.signals().size());
}

namespace {
std::size_t position(const runtime::Graph& g, std::size_t node) {
  const auto& o = g.order();
  return static_cast<std::size_t>(std::find(o.begin(), o.end(), node) - o.begin());
}

// The table's columns explained, in table_columns' order (<name>.meta.json, table_room.h).
std::vector<runtime::ColumnMeta> table_meta(const fw::Setup& s) {
  std::vector<runtime::ColumnMeta> m = {{"k", "", "the tick"},
                                        {"t", "s", "the tick's time k * period"}};
  for (const auto& sig : s.signals()) m.push_back({sig.name, sig.unit, sig.doc});
  m.push_back({"safe", "", "1 while the component was in safe mode"});
  for (const auto& in : s.inputs()) {
    m.push_back({"age_" + in->name() + "_ms", "ms",
                 "age of the newest sample on input " + in->name() + " (0 before the first)"});
  }
  return m;
}
}  // namespace

void ComponentHost::connect() {
  const runtime::Graph& g = graph();
  for (const auto& port : setup_.inputs()) {
    Input in;
    in.port = port.get();
    for (const runtime::GraphEdge& e : g.edges()) {
      if (e.in != port.get()) continue;
      const bool direct = e.relay == runtime::GraphEdge::kNone;
      const runtime::DdsSettings& dds = deployment().dds;
      const std::string& profile = deployment().lockstep ? dds.lockstep_profile
                                   : direct              ? dds.periodic_profile
                                                         : dds.delayed_profile;
      in.reader = wire_type(port->type()).reader(ctx(), e.topic, profile, *port);
      // As the simulator's schedule has it: a producer stepped earlier in the tick (by phase,
      // then by the deployment's order) is read at the same tick, any other at the next.
      in.lag = direct && position(g, e.from) > position(g, e.to) ? 1 : 0;
      in.newest_only = direct;
      // As the simulator's channel link sizes it: every sample a tick releases arrives.
      if (!direct && deployment().lockstep) port->reserve(e.capacity);
      in.producer = g.nodes()[e.from].name();
      watch_transit(e.topic, in.reader->transit());
    }
    inputs_.push_back(std::move(in));
  }
  for (const auto& port : setup_.outputs()) {
    const std::string& topic = g.output_topic(index(), port->name());
    if (topic.empty()) continue;  // nobody reads it
    const runtime::DdsSettings& dds = deployment().dds;
    const bool lockstep = deployment().lockstep;
    Output out{port.get(),
               wire_type(port->type())
                   .writer(ctx(), topic, lockstep ? dds.lockstep_profile : dds.periodic_profile),
               1};
    if (lockstep) {
      out.readers = static_cast<int>(std::count_if(
          g.edges().begin(), g.edges().end(),
          [&](const runtime::GraphEdge& e) { return e.from == index() && e.out == port.get(); }));
    }
    outputs_.push_back(std::move(out));
  }
}

std::string ComponentHost::unmatched() const {
  std::string out;
  for (const Input& in : inputs_) {
    if (in.reader && in.reader->status().matched == 0) {
      out += (out.empty() ? "" : ", ") + std::string("input ") + in.port->name() + " (from " +
             in.producer + ")";
    }
  }
  for (const Output& out_port : outputs_) {
    if (out_port.writer->matched() < out_port.readers) {
      out += (out.empty() ? "" : ", ") + std::string("output ") + out_port.port->name();
    }
  }
  return out;
}

bool ComponentHost::matched() const {
  for (const Input& in : inputs_) {
    if (in.reader && in.reader->status().matched == 0) return false;
  }
  for (const Output& out : outputs_) {
    if (out.writer->matched() < out.readers) return false;
  }
  return true;
}

void ComponentHost::read_inputs(double t) {
  for (Input& in : inputs_) {
    in.port->begin_tick(t);
    if (in.reader) count_in(in.reader->take());
  }
  health_in_.take_each([this](const tether_msgs::ComponentHealth& h) {
    for (Input& in : inputs_) {
      if (h.name() == in.producer) in.producer_state = static_cast<HealthState>(h.state());
    }
  });
  const bool on_deadline = deployment().dds.safe_on_deadline;
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    Input& in = inputs_[i];
    fw::InputCondition& c = conditions_[i];
    c = {};
    if (!in.reader) continue;
    const bool fresh = in.port->fresh();
    // Lost liveliness holds until the producer speaks again: a fresh sample proves it alive
    // even if the lease callback has not caught up (under load it can lag the data).
    const std::uint64_t lost = in.reader->status().liveliness_lost.load();
    in.lost = (in.lost || lost > in.lost_seen) && !fresh;
    in.lost_seen = lost;
    const std::uint64_t missed = in.reader->status().deadline_misses.load();
    in.late = on_deadline && (in.late || missed > in.missed_seen) && !fresh;
    in.missed_seen = missed;
    c.lost = in.lost;
    c.late = in.late;
    // The producer's own health says so at once; its flagged samples say so once they crossed.
    c.producer_safe = in.producer_state == HealthState::kSafe ||
                      (in.port->has_data() && in.port->newest_header().safe);
  }
}

void ComponentHost::tick(long k, double t) {
  read_inputs(t);
  const bool last = k >= ticks();
  const bool safe = safety_.update(t, conditions_.data(), diverged_ ? kDiverged : nullptr, last,
                                   component_.link_round_trip_s(), tick_on_time_);
  component_.step(fw::Tick{k, t, safe, safety_.safe_for_s(t), last});
  // Recorded before anything leaves: a kill between the two then never loses the row of a
  // sample its consumers got.
  record(k, t);
  const fw::SampleHeader h{k, safe, t};
  for (Output& out : outputs_) {
    if (!out.port->written()) continue;
    out.writer->write(*out.port, h);
    out.port->taken();
    count_out();
  }
  check_divergence(t);
  publish_signals(k, t);
  for (std::size_t i = 0; i < safety_.inputs(); ++i) {
    max_input_age_s_ = std::max(max_input_age_s_, safety_.max_age_seen_s(i));
  }
}

bool ComponentHost::lockstep_begin() {
  component_.initial_outputs();
  return write_outputs(-1, fw::SampleHeader{-1, false, 0.0});
}

// What the lockstep simulator's step_node does, with the inputs taken from DDS once their
// producers' ticks came: only the producer's flag says it is safe (health and liveliness are
// timing, which a lockstep run has none of).
bool ComponentHost::lockstep_tick(long k, double t) {
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    Input& in = inputs_[i];
    in.port->begin_tick(t);
    conditions_[i] = {};
    if (!in.reader) continue;
    if (!in.reader->take_through(k - in.lag, in.newest_only, kLockstepWait_s)) {
      if (in.reader->lost_after() != kNoTickYet) {
        log().error("lockstep: a message of {} (input {}) after its tick {} was lost", in.producer,
                    in.port->name(), in.reader->lost_after());
      } else {
        log().error("lockstep: tick {} of {} (input {}) did not come within {:.0f} s", k - in.lag,
                    in.producer, in.port->name(), kLockstepWait_s);
      }
      return false;
    }
    conditions_[i].producer_safe = in.port->has_data() && in.port->newest_header().safe;
  }
  const bool last = k >= ticks();
  const bool safe = safety_.update(t, conditions_.data(), diverged_ ? kDiverged : nullptr, last,
                                   component_.link_round_trip_s());
  component_.step(fw::Tick{k, t, safe, safety_.safe_for_s(t), last});
  record(k, t);
  if (!write_outputs(k, fw::SampleHeader{k, safe, t})) return false;
  check_divergence(t);
  publish_signals(k, t);
  return true;
}

// Every output ends the tick: with its sample when the component wrote one, else a marker.
// False when Fast DDS refused one (named in the log).
bool ComponentHost::write_outputs(long k, const fw::SampleHeader& h) {
  bool ok = true;
  for (Output& out : outputs_) {
    const bool sample = out.port->written();
    const bool sent =
        sample ? out.writer->write_end_of_tick(*out.port, h) : out.writer->write_marker(k);
    if (sample && sent) count_out();
    if (!sent) log().error("lockstep: Fast DDS refused output {} at tick {}", out.port->name(), k);
    ok = ok && sent;
    out.port->taken();
  }
  return ok;
}

void ComponentHost::check_divergence(double t) {
  if (diverged_) return;
  const runtime::DivergenceLimits& lim = deployment().divergence;
  for (const fw::SignalInfo& s : setup_.signals()) {
    if (s.limit == fw::SignalLimit::kNone) continue;
    const double v = *s.value;
    const double bound =
        s.limit == fw::SignalLimit::kPosition ? lim.max_position_m : lim.max_command_n;
    if (!std::isfinite(v) || std::abs(v) > bound) {
      diverged_ = true;
      say(launch::protocol::diverged(t));
      return;
    }
  }
}

void ComponentHost::publish_signals(long k, double t) {
  if (signals_out_.matched() == 0) return;  // nobody watches: no cost on the loop
  frame_.tick(k);
  frame_.t(t);
  frame_.mode(safety_.safe() ? 1 : 0);
  const auto& sigs = setup_.signals();
  for (std::size_t i = 0; i < sigs.size(); ++i) frame_.values()[i] = *sigs[i].value;
  signals_out_.write(frame_);
}

void ComponentHost::record(long k, double t) {
  double* r = table_.row(k);
  if (!r) return;
  std::size_t c = 0;
  r[c++] = static_cast<double>(k);
  r[c++] = t;
  for (const auto& s : setup_.signals()) r[c++] = *s.value;
  r[c++] = safety_.safe() ? 1.0 : 0.0;
  for (std::size_t i = 0; i < safety_.inputs(); ++i) {
    r[c++] = safety_.seen(i) ? safety_.age_s(i) * 1e3 : 0.0;
  }
  table_.commit(k);
}

void ComponentHost::on_join(long) {
  const LastRow& r = earlier();
  if (r.found) {
    fw::RecordedState s;
    s.k = r.k;
    s.t = r.at("t", 0.0);
    s.values = r.values;
    component_.resume(s);
    log().info("resuming from the state recorded at t = {:.3f} s (tick {})", s.t, s.k);
  } else {
    log().warn("no earlier state recorded: starting from the initial state");
  }
  // What it resumes under (the hand's law, the wall's) comes on direct connections: have it
  // by the first tick.
  for (const runtime::GraphEdge& e : graph().edges()) {
    if (e.to != index() || e.relay != runtime::GraphEdge::kNone) continue;
    for (Input& in : inputs_) {
      if (in.port == e.in && in.reader && !in.reader->wait_for_data(kFirstSampleWait_s)) {
        log().warn("no sample on {} yet", e.topic);
      }
    }
  }
}

void ComponentHost::finish(const std::string& csv, nlohmann::ordered_json& stats) {
  for (const Input& in : inputs_) {
    if (!in.reader) continue;
    deadline_misses_ += in.reader->status().deadline_misses.load();
    liveliness_lost_ += in.reader->status().liveliness_lost.load();
  }
  safe_episodes_ = safety_.episodes();
  table_.write_csv(csv);
  runtime::write_columns_meta(csv, table_meta(setup_));
  stats["diverged"] = diverged_;
  std::uint64_t older = 0;
  for (const Input& in : inputs_) older += in.port->older_refused();
  stats["older_samples_refused"] = older;
  nlohmann::ordered_json& counters = stats["counters"];
  counters = nlohmann::ordered_json::object();
  for (const auto& [name, count] : component_.counters()) counters[name] = count;
}

}  // namespace tether::dds
