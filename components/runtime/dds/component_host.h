// The DDS host of one component instance: its inputs read from the topics the wiring gives
// them, its outputs written to its own, safe mode from the port layer (framework/safety.h)
// with what DDS adds (liveliness lost, a missed deadline, a producer's health saying safe),
// its declared signals in a table (tmpfs-backed: it survives kill -9) and on a topic for the
// monitor. The component itself is the one the lockstep simulator steps.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/safety.h"
#include "runtime/dds/participant_app.h"
#include "runtime/dds/table.h"
#include "runtime/dds/wire.h"

namespace tether::dds {

class ComponentHost final : public ParticipantApp {
 public:
  ComponentHost(const runtime::Deployment& d, const std::string& instance,
                const std::string& run_dir);

 private:
  struct Input {
    fw::InputPort* port = nullptr;
    std::unique_ptr<WireReader> reader;  // null: an optional input left unconnected
    std::string producer;                // the instance that writes what it reads
    HealthState producer_state = HealthState::kStarting;
    std::uint64_t lost_seen = 0;
    std::uint64_t missed_seen = 0;
    bool lost = false;
    bool late = false;
    // `run --lockstep`: the producer's tick this one needs (k - lag: 0 when it steps earlier
    // in the tick or its samples come through a relay, 1 otherwise), all its samples or the
    // newest.
    long lag = 0;
    bool newest_only = true;
  };
  struct Output {
    fw::OutputPort* port = nullptr;
    std::unique_ptr<WireWriter> writer;
    // Readers it must have matched before the run starts: one in real time (a sample lost
    // before a late match is superseded anyway); in lockstep every consumer of the wiring,
    // since a reliable, volatile writer never sends what it wrote before a reader matched.
    int readers = 1;
  };
  using SignalWriter = Writer<tether_msgs::SignalFrame, tether_msgs::SignalFramePubSubType>;

  bool is_safe() const override { return safety_.safe(); }
  bool matched() const override;
  std::string unmatched() const override;
  void tick(long k, double t) override;
  void on_join(long k) override;
  bool lockstep_begin() override;
  bool lockstep_tick(long k, double t) override;
  void finish(const std::string& csv, nlohmann::ordered_json& stats) override;

  void connect();
  void read_inputs(double t);
  void check_divergence(double t);
  void publish_signals(long k, double t);
  void record(long k, double t);
  bool write_outputs(long k, const fw::SampleHeader& h);

  fw::Component& component_;
  fw::Setup& setup_;
  std::vector<Input> inputs_;
  std::vector<Output> outputs_;
  HealthReader health_in_;
  fw::Safety safety_;
  std::vector<fw::InputCondition> conditions_;
  SignalWriter signals_out_;
  tether_msgs::SignalFrame frame_;
  Table table_;
  bool diverged_ = false;
};

}  // namespace tether::dds
