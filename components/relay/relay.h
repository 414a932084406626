// The delay-shaping relay: the only place where delay is imposed. It sits on every
// controller path. Commands get tau1 on the way to the slave and the same tau1 as padding
// on the way to the master; measurements get tau2 from both devices (the master's as
// padding), so every channel carries the round trip d = tau1 + tau2 (paper §III).
// Delays are indexed by arrival time: what leaves at egress entered at egress - tau(egress).
// Every forwarded sample is stamped (ingress, egress, imposed delay).
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "common/samples.h"
#include "model/delay_profile.h"
#include "relay/relay_faults.h"

namespace tether {

struct RelayParams {
  std::shared_ptr<const model::DelayProfile> tau1;  // command path
  std::shared_ptr<const model::DelayProfile> tau2;  // measurement path
  std::size_t capacity = 8192;     // samples held per channel (>= max delay / period)
  std::vector<RelayFault> faults;  // injected on schedule (relay_faults.h)
  std::uint64_t fault_seed = 1;
  void validate() const;  // throws ParamError
};

class Relay {
 public:
  explicit Relay(const RelayParams& params);

  // Ingress of one sample at time now.
  void send_command(const CommandSample& c, double now);
  void send_slave_state(const DeviceSample& s, double now);
  void send_master_state(const DeviceSample& s, double now);

  // Egress: everything due by now, in arrival order. Returns how many were written to out
  // (at most cap; the oldest due are dropped first if more were due, and counted).
  std::size_t release_commands(RelayChannel ch, double now, DeliveredCommand* out, std::size_t cap);
  // The newest due state on a measurement channel; false when none became due.
  bool release_state(RelayChannel ch, double now, DeviceSample& out);

  // The stamp of the last sample forwarded on a channel, and the delay imposed now.
  const RelayStamp& last_stamp(RelayChannel ch) const { return last_[index(ch)]; }
  double imposed(RelayChannel ch, double t) const;
  std::uint64_t forwarded(RelayChannel ch) const { return forwarded_[index(ch)]; }
  std::uint64_t overflowed() const { return overflowed_; }
  const FaultCounters& fault_counters() const { return faults_.counters(); }

 private:
  struct Held {
    double ingress = 0.0;
    double egress = 0.0;
    std::uint64_t seq = 0;
    CommandSample command;
    DeviceSample state;
  };
  static std::size_t index(RelayChannel ch) { return static_cast<std::size_t>(ch); }
  const model::DelayProfile& profile(RelayChannel ch) const;
  void hold(RelayChannel ch, Held h);
  void push(std::size_t i, const Held& h);
  // Moves the due entries of a channel to due_ (sorted by egress) and compacts the queue.
  std::size_t collect_due(RelayChannel ch, double now);

  RelayParams params_;
  FaultInjector faults_;
  std::array<std::vector<Held>, kRelayChannels> queue_;
  std::array<std::size_t, kRelayChannels> size_{};
  std::vector<Held> due_;
  std::array<RelayStamp, kRelayChannels> last_{};
  std::array<std::uint64_t, kRelayChannels> forwarded_{};
  std::array<std::uint64_t, kRelayChannels> seq_{};
  std::uint64_t overflowed_ = 0;
};

}  // namespace tether
