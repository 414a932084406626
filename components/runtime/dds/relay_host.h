// A relay as a participant: the only place where delay is shaped. It takes every sample on
// each channel's producer topic as it arrives, holds it in the same delay channel (profile,
// faults) the lockstep simulator uses, and publishes it so that it is in the consumer's
// reader just before the consumer's first tick at or after its network arrival time. On one
// host every process shares CLOCK_MONOTONIC and the epoch, so the relay knows those ticks
// exactly; the transport and the pick-up phase then add nothing to the round trip the
// profile asks for, down to the base that the phases themselves impose.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "runtime/dds/participant_app.h"
#include "runtime/dds/table.h"
#include "runtime/dds/wire.h"

namespace tether::dds {

class RelayHost final : public ParticipantApp {
 public:
  RelayHost(const runtime::Deployment& d, const std::string& instance, const std::string& run_dir);

 private:
  struct Channel {
    std::unique_ptr<WireChannel> wire;
    IngressClock clock;
    double consumer_phase = 0.0;
    std::uint16_t index = 0;
    std::size_t producer = 0;  // graph nodes, for the lockstep order
    std::size_t consumer = 0;
  };
  using StampWriter = Writer<tether_msgs::RelayStamp, tether_msgs::RelayStampPubSubType>;

  // Its own faster loop in real time; in lockstep, once per control tick as the simulator.
  double period_s() const override {
    return deployment().lockstep ? deployment().period_s : 1.0 / settings_.rate_hz;
  }
  // A quarter period after the devices and before the controller: each sample has reached
  // the relay by the relay tick that must forward it.
  double phase() const override { return node().phase; }
  bool matched() const override;
  void tick(long k, double t) override;
  bool lockstep_begin() override;
  bool lockstep_tick(long k, double t) override;
  void step_and_record(long control_tick, double t, bool last);
  void finish(const std::string& csv, nlohmann::ordered_json& stats) override;
  // The release horizon for a consumer ticking at `phase`: its next tick.
  double horizon(double now, double phase) const;
  void stamp(const Channel& c, const fw::ChannelStamp& s, double published_at);

  fw::ChannelHost& host_;
  const fw::ChannelSettings& settings_;
  std::vector<Channel> channels_;
  StampWriter stamps_out_;
  tether_msgs::RelayStamp stamp_msg_;
  std::uint64_t late_ = 0;  // samples that reached the relay after they were due
  Table table_;
};

}  // namespace tether::dds
