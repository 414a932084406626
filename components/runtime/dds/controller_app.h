// Controller host. It reads the relay's delayed device states for control and the devices'
// raw states only to know they are alive: a killed device is noticed within the input-age
// bound, long before its last delayed samples have drained out of the relay.
#pragma once

#include "controller/controller.h"
#include "runtime/dds/component_app.h"
#include "runtime/dds/device_apps.h"
#include "runtime/dds/table.h"

namespace tether::dds {

class ControllerApp final : public ComponentApp {
 public:
  ControllerApp(const runtime::Deployment& d, const std::string& run_dir);

 private:
  double phase() const override { return deployment().dds.controller_phase; }
  bool is_safe() const override { return safe_.safe(); }
  bool matched() const override;
  void tick(long k, double t) override;
  std::string finish(const std::string& csv) override;
  const char* unsafe_reason() const;

  Controller controller_;
  StateReader master_delayed_;
  StateReader slave_delayed_;
  StateReader master_raw_;
  StateReader slave_raw_;
  CommandWriter command_out_;
  Writer<tether_msgs::ControllerTelemetry, tether_msgs::ControllerTelemetryPubSubType>
      telemetry_out_;
  tether_msgs::Command command_msg_;
  tether_msgs::ControllerTelemetry telemetry_msg_;
  InputAge ages_[4];  // master delayed, slave delayed, master raw, slave raw
  SafeMode safe_;
  DeviceSample master_;
  DeviceSample slave_;
  bool diverged_ = false;
  bool frozen_ = false;
  // What the core last computed: a frozen controller publishes and records it (inactive)
  // rather than zeros, which read as a delay and θ̂ dropping to 0.
  ControllerTelemetry last_telemetry_;
  bool master_lost_ = false;
  bool slave_lost_ = false;
  std::uint64_t master_lost_seen_ = 0;
  std::uint64_t slave_lost_seen_ = 0;
  bool master_late_ = false;
  bool slave_late_ = false;
  std::uint64_t master_missed_seen_ = 0;
  std::uint64_t slave_missed_seen_ = 0;
  double safe_since_ = 0.0;
  std::uint64_t older_states_ = 0;  // measurements refused as older than one taken
  Table table_;
};

}  // namespace tether::dds
