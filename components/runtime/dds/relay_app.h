// The relay as a participant: the only place where delay is shaped. It takes every command
// and device state as it arrives, holds it in the same Relay component the lockstep
// simulator uses, and publishes it so that it is in the consumer's reader just before the
// consumer's first tick at or after its network arrival time. On one host every process
// shares CLOCK_MONOTONIC and the epoch, so the relay knows those ticks exactly; the transport
// and the pick-up phase then add nothing to the round trip the profile asks for, down to
// the base that the phases themselves impose.
#pragma once

#include <vector>

#include "relay/relay.h"
#include "runtime/dds/component_app.h"
#include "runtime/dds/device_apps.h"
#include "runtime/dds/table.h"

namespace tether::dds {

class RelayApp final : public ComponentApp {
 public:
  RelayApp(const runtime::Deployment& d, const std::string& run_dir);

 private:
  double period_s() const override { return 1.0 / deployment().dds.relay_rate_hz; }
  // A quarter period after the devices and before the controller: each sample has reached
  // the relay by the relay tick that must forward it.
  double phase() const override { return 0.25; }
  bool matched() const override;
  void tick(long k, double t) override;
  std::string finish(const std::string& csv) override;
  // The release horizon for a consumer ticking at `phase`: its next tick.
  double horizon(double now, double phase) const;
  void stamp(RelayChannel ch, double published_at);

  Relay relay_;
  CommandReader command_in_;
  StateReader master_in_;
  StateReader slave_in_;
  CommandWriter to_master_;
  CommandWriter to_slave_;
  StateWriter master_out_;
  StateWriter slave_out_;
  Writer<tether_msgs::RelayStamp, tether_msgs::RelayStampPubSubType> stamps_out_;
  tether_msgs::Command command_msg_;
  tether_msgs::DeviceState state_msg_;
  tether_msgs::RelayStamp stamp_msg_;
  std::vector<DeliveredCommand> due_;
  std::uint64_t late_ = 0;           // samples that reached the relay after they were due
  std::uint64_t future_stamps_ = 0;  // stamps ahead of our clock at receipt (clamped)
  Table table_;
};

}  // namespace tether::dds
