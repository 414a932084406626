// One connection routed through a relay: a delay line with its own profile, indexed by
// arrival time (what leaves at egress entered at egress - tau(egress)), and the faults the
// relay injects on it. Type-agnostic: it decides when (and whether, and how often) a sample
// arrives; the samples themselves wait in a ChannelQueue of their own type.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "framework/faults.h"
#include "model/delay_profile.h"
#include "model/known_delay.h"

namespace tether::fw {

class DelayChannel {
 public:
  DelayChannel(std::string name, std::shared_ptr<const model::DelayProfile> profile,
               std::size_t index, FaultInjector* faults)
      : name_(std::move(name)), profile_(std::move(profile)), index_(index), faults_(faults) {}

  // The sample of producer tick `tick` entering at `ingress`: 0 (lost), 1 or 2 (duplicated)
  // copies, their egress times.
  int route(double ingress, long tick, double& egress, double& copy_egress) {
    egress = model::KnownDelay::arrival(*profile_, ingress);
    if (!faults_ || faults_->empty()) return 1;
    copy_egress = egress;
    return faults_->apply(index_, ingress, tick, egress, copy_egress);
  }
  std::uint64_t next_seq() { return seq_++; }
  double imposed(double t) const { return profile_->value(t); }  // the profile at t
  const std::string& name() const { return name_; }
  std::size_t index() const { return index_; }
  const model::DelayProfile& profile() const { return *profile_; }

 private:
  std::string name_;
  std::shared_ptr<const model::DelayProfile> profile_;
  std::size_t index_;
  FaultInjector* faults_;
  std::uint64_t seq_ = 0;
};

// A channel's forwarding record: what the relay last let through.
struct ChannelStamp {
  std::uint64_t seq = 0;
  double ingress = 0.0;
  double egress = 0.0;
};

}  // namespace tether::fw
