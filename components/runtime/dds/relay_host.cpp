#include "runtime/dds/relay_host.h"

#include "runtime/config/yaml_reader.h"
#include "runtime/dds/component_host.h"
#include "runtime/dds/table_room.h"
#include "runtime/record/columns_meta.h"

#include <cmath>

namespace tether::dds {
RelayHost::RelayHost(const runtime::Deployment& d, const std::string& instance,
                     const std::string& run_dir)
    : ParticipantApp(d, instance, run_dir),
      host_(*node().channels),
      settings_(host_.settings()),
      stamps_out_(ctx(), stamps_topic(*d.find(instance)), d.dds.periodic_profile),
      table_(table_columns(node()), static_cast<long>(std::llround(d.duration_s / d.period_s)),
             first_row()) {
  if (d.lockstep) table_.exact_all();  // merged into the recording: exactly (component_host)
  const runtime::Graph& g = graph();
  for (const runtime::GraphEdge& e : g.edges()) {
    if (e.relay != index()) continue;
    Channel c;
    const std::string& in_topic = g.output_topic(e.from, e.spec->from.port);
    const std::string& in_profile = d.lockstep ? d.dds.lockstep_profile : d.dds.periodic_profile;
    const std::string& out_profile = d.lockstep ? d.dds.lockstep_profile : d.dds.delayed_profile;
    c.wire = wire_type(e.out->type())
                 .channel(ctx(), in_topic, in_profile, e.topic, out_profile,
                          host_.channel(e.channel), settings_.capacity);
    c.producer = e.from;
    c.consumer = e.to;
    c.clock.period_s = d.period_s;
    c.clock.producer_phase = g.nodes()[e.from].phase;
    c.consumer_phase = g.nodes()[e.to].phase;
    c.index = static_cast<std::uint16_t>(e.channel);
    watch_transit(in_topic + "->" + e.topic, c.wire->transit());
    channels_.push_back(std::move(c));
  }
}

bool RelayHost::matched() const {
  for (const Channel& c : channels_) {
    if (c.wire->status().matched == 0 || c.wire->out_matched() == 0) return false;
  }
  return true;
}

double RelayHost::horizon(double now, double phase) const {
  // Everything due by the consumer's next tick goes out now: a held sample then has at
  // least a quarter period (and mostly three quarters) to cross to the consumer, and none
  // can be seen a tick early, since the consumer's previous tick has passed.
  const double Ts = deployment().period_s;
  return (std::ceil(now / Ts - phase) + phase) * Ts;
}

void RelayHost::stamp(const Channel& c, const fw::ChannelStamp& s, double published_at) {
  stamp_msg_.channel(c.index);
  stamp_msg_.seq(s.seq);
  stamp_msg_.ingress(s.ingress);
  stamp_msg_.egress(s.egress);
  stamp_msg_.imposed(s.egress - s.ingress);
  stamp_msg_.profile(host_.channel(c.index).imposed(s.egress));
  stamp_msg_.base(published_at - s.egress);  // negative: published ahead of the arrival time
  stamps_out_.write(stamp_msg_);
}

void RelayHost::tick(long k, double now) {
  const double Ts = deployment().period_s;
  // Ingress: the network's clock starts when the producer sent the sample, not when it
  // reached us, so transport to the relay is part of the shaped delay.
  const double received = clock_s();
  for (Channel& c : channels_) {
    c.clock.received = received;
    count_in(c.wire->take(c.clock));
  }
  for (Channel& c : channels_) {
    fw::ChannelStamp s;
    if (!c.wire->release_newest(horizon(now, c.consumer_phase), s)) continue;
    if (s.egress < now - Ts) ++late_;
    count_out();
    stamp(c, s, now);
  }
  const long per_tick = std::max<long>(1, std::lround(Ts / period_s()));
  if (k % per_tick != 0) return;
  step_and_record(k / per_tick, now, false);  // whole control periods: the table's row
}

void RelayHost::step_and_record(long control_tick, double t, bool last) {
  node().component->step(fw::Tick{control_tick, t, false, 0.0, last});
  if (double* r = table_.row(control_tick)) {
    std::size_t i = 0;
    r[i++] = static_cast<double>(control_tick);
    r[i++] = t;
    for (const auto& sig : node().setup->signals()) r[i++] = *sig.value;
    table_.commit(control_tick);
  }
}

// The producers' initial outputs enter their channels, as the simulator's links take them.
bool RelayHost::lockstep_begin() {
  for (Channel& c : channels_) {
    if (!c.wire->enter_through(-1, deployment().period_s, kLockstepWait_s)) {
      log().error("lockstep: the initial outputs of {} did not come within {:.0f} s",
                  graph().nodes()[c.producer].name(), kLockstepWait_s);
      return false;
    }
  }
  return true;
}

// The simulator's tick, for the part of it that is this relay's: in the schedule's order,
// each channel's due samples go to its consumer before the consumer steps, the relay's own
// step where it is scheduled, and each producer's samples enter once the producer stepped.
bool RelayHost::lockstep_tick(long k, double t) {
  const double Ts = deployment().period_s;
  for (const std::size_t n : graph().order()) {
    for (Channel& c : channels_) {
      if (c.consumer != n) continue;
      count_out(c.wire->release_due(k, t));
      if (c.wire->write_failed()) {
        log().error("lockstep: Fast DDS refused a sample of {} at tick {}",
                    host_.channel(c.index).name(), k);
        return false;
      }
    }
    if (n == index()) step_and_record(k, t, k >= ticks());
    for (Channel& c : channels_) {
      if (c.producer != n) continue;
      if (!c.wire->enter_through(k, Ts, kLockstepWait_s)) {
        if (c.wire->lost_after() != kNoTickYet) {
          log().error("lockstep: a message of {} after its tick {} was lost",
                      graph().nodes()[n].name(), c.wire->lost_after());
        } else {
          log().error("lockstep: tick {} of {} did not come within {:.0f} s", k,
                      graph().nodes()[n].name(), kLockstepWait_s);
        }
        return false;
      }
    }
  }
  return true;
}

namespace {

nlohmann::ordered_json counters_json(const fw::FaultCounters& f) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const fw::FaultKind k : fw::kAllFaultKinds) j[fw::fault_counter_name(k)] = f.of(k);
  return j;
}

}  // namespace

void RelayHost::finish(const std::string& csv, nlohmann::ordered_json& stats) {
  std::uint64_t overflowed = 0, future = 0;
  for (const Channel& c : channels_) {
    deadline_misses_ += c.wire->status().deadline_misses.load();
    overflowed += c.wire->overflowed();
    future += c.clock.future;
  }
  table_.write_csv(csv);
  std::vector<runtime::ColumnMeta> meta = {{"k", "", "the control tick"},
                                           {"t", "s", "its time on the relay's clock"}};
  for (const auto& sig : node().setup->signals()) meta.push_back({sig.name, sig.unit, sig.doc});
  runtime::write_columns_meta(csv, meta);
  stats["late"] = late_;
  stats["future_stamps"] = future;
  stats["overflowed"] = overflowed;
  stats["faults"] = counters_json(host_.fault_counters());
  nlohmann::ordered_json& ch = stats["channels"];
  ch = nlohmann::ordered_json::object();
  for (const Channel& c : channels_) {
    ch[host_.channel(c.index).name()] = {{"entered", c.wire->entered()},
                                         {"missed", c.wire->missed()},
                                         {"forwarded", c.wire->forwarded()},
                                         {"overflowed", c.wire->overflowed()},
                                         {"faults", counters_json(host_.fault_counters(c.index))}};
  }
}

std::unique_ptr<ParticipantApp> make_participant(const runtime::Deployment& d,
                                                 const std::string& instance,
                                                 const std::string& run_dir) {
  const runtime::InstanceSpec* spec = d.find(instance);
  if (!spec) {
    throw runtime::DeploymentError(d.source_path + ": no component instance '" + instance + "'");
  }
  if (spec->params->clone()->channel_settings()) {
    return std::make_unique<RelayHost>(d, instance, run_dir);
  }
  return std::make_unique<ComponentHost>(d, instance, run_dir);
}

}  // namespace tether::dds
