// relay/delay-shaping: the only place where delay is imposed. Each connection routed
// through it is a channel with its own delay profile (indexed by arrival time) and the
// relay's faults. In the lockstep simulator the channels sit between producer and consumer;
// as a DDS participant it takes every sample as it arrives and publishes it so that it is in
// the consumer's reader just before the consumer's first tick at or after its arrival time.
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include "framework/registry.h"
#include "relay/relay_params.h"

namespace tether {
namespace {

class RelayComponent final : public fw::Component, public fw::ChannelHost {
 public:
  using Params = RelayParams;
  RelayComponent(const RelayParams& p, fw::Setup& s)
      : params_(p),
        faults_(p.faults, static_cast<std::uint64_t>(p.fault_seed), p.channels.size()),
        imposed_(p.channels.size(), 0.0) {
    s.phase(0.25);
    channels_.reserve(p.channels.size());
    for (std::size_t i = 0; i < p.channels.size(); ++i) {
      const fw::ChannelConfig& c = p.channels[i];
      channels_.emplace_back(c.name, c.delay, i, &faults_);
      s.signal(c.name + ".delay", "s", "the delay the channel imposes now (" + c.description + ")",
               &imposed_[i]);
    }
    // The faults' evidence: how many samples each kind has touched so far.
    for (std::size_t i = 0; i < std::size(fw::kAllFaultKinds); ++i) {
      const fw::FaultKind k = fw::kAllFaultKinds[i];
      s.signal(std::string("fault.") + fw::fault_counter_name(k), "",
               std::string("samples the ") + fw::fault_kind_name(k) + " faults touched so far",
               &counted_[i]);
    }
  }
  void step(const fw::Tick& tick) override {
    for (std::size_t i = 0; i < channels_.size(); ++i) imposed_[i] = channels_[i].imposed(tick.t);
    const fw::FaultCounters& c = faults_.counters();
    for (std::size_t i = 0; i < std::size(fw::kAllFaultKinds); ++i) {
      counted_[i] = static_cast<double>(c.of(fw::kAllFaultKinds[i]));
    }
  }
  std::size_t channel_count() const override { return channels_.size(); }
  fw::DelayChannel& channel(std::size_t i) override { return channels_[i]; }
  const fw::ChannelSettings& settings() const override { return params_; }
  const fw::FaultCounters& fault_counters() const override { return faults_.counters(); }
  const fw::FaultCounters& fault_counters(std::size_t ch) const override {
    return faults_.counters(ch);
  }

 private:
  RelayParams params_;
  fw::FaultInjector faults_;
  std::vector<fw::DelayChannel> channels_;
  std::vector<double> imposed_;
  double counted_[std::size(fw::kAllFaultKinds)] = {};
};

}  // namespace

TETHER_COMPONENT(RelayComponent, "relay/delay-shaping",
                 "Delay channels with profiles and faults, one per connection routed through it");

}  // namespace tether
