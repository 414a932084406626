// A component that hosts delay channels: a relay. Every connection the deployment routes
// through it is one channel with its own delay profile (and the relay's faults). The hosts
// move the samples: the lockstep executor holds them in ChannelQueues between producer and
// consumer; the DDS relay process reads the producer's topic and writes the consumer's.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/delay_channel.h"
#include "framework/faults.h"
#include "model/delay_profile.h"

namespace tether::fw {

// One channel as the graph describes it (filled in by the graph builder, not read from the
// component's own YAML section).
struct ChannelConfig {
  std::string name;  // unique within its relay, e.g. command_to_slave
  std::shared_ptr<const model::DelayProfile> delay;
  std::string description;
  double producer_phase = 0.0;  // fraction of the period the producer writes at
  double consumer_phase = 0.0;  // and the consumer reads at
};

// What a channel host's parameters carry besides their own fields.
struct ChannelSettings {
  std::vector<ChannelConfig> channels;
  std::vector<RelayFault> faults;
  std::size_t capacity = 8192;  // samples held per channel (>= the longest delay / period)
  double rate_hz = 2000.0;      // the distributed relay's loop: faster than the control period
};

class ChannelHost {
 public:
  virtual ~ChannelHost() = default;
  virtual std::size_t channel_count() const = 0;
  virtual DelayChannel& channel(std::size_t i) = 0;
  virtual const ChannelSettings& settings() const = 0;
  virtual const FaultCounters& fault_counters() const = 0;  // all channels
  virtual const FaultCounters& fault_counters(std::size_t channel) const = 0;
};

}  // namespace tether::fw
