// What a controller step took in, as signals of its table, exactly (SignalFormat::kExact):
// both device samples as delivered, whether the devices refused commands, whether the core
// was frozen, and the suspend() of this tick. Enough to replay a real-time run through
// Controller::step and get the same commands and estimates bit for bit
// (integration.PaperRun). Declared only when controller.record_inputs is on.
#pragma once

#include <limits>
#include <string>

#include "common/samples.h"
#include "framework/setup.h"

namespace tether {

class RecordedInputs {
 public:
  void declare(fw::Setup& s) {
    using fw::SignalFormat;
    s.signal("in_refused", "", "the devices refused commands this step", &refused_,
             SignalFormat::kFlag);
    s.signal("in_frozen", "", "the core was frozen (a long safe episode): no step", &frozen_,
             SignalFormat::kFlag);
    s.signal("in_suspend_since", "s", "suspend(since) called this tick (NaN: not)", &suspend_,
             SignalFormat::kExact);
    device(s, "master", master_);
    device(s, "slave", slave_);
  }
  // Allocation-free: a copy of what the step is given.
  void capture(const DeviceSample* master, const DeviceSample* slave, bool refused, bool frozen,
               double suspend_since) {
    master_.set(master);
    slave_.set(slave);
    refused_ = refused ? 1.0 : 0.0;
    frozen_ = frozen ? 1.0 : 0.0;
    suspend_ = suspend_since;
  }

 private:
  struct Device {
    double has = 0.0, stamp = 0.0, x = 0.0, v = 0.0, force = 0.0, has_command = 0.0, seq = 0.0,
           sent_at = 0.0, applied_at = 0.0;
    void set(const DeviceSample* d) {
      has = d ? 1.0 : 0.0;
      if (!d) return;
      stamp = d->stamp;
      x = d->x[0];  // one axis: record_inputs refuses more
      v = d->v[0];
      force = d->force[0];
      has_command = d->has_command ? 1.0 : 0.0;
      seq = static_cast<double>(d->command_seq);
      sent_at = d->command_sent_at;
      applied_at = d->command_applied_at;
    }
  };
  static void device(fw::Setup& s, const std::string& name, Device& d) {
    using fw::SignalFormat;
    const std::string p = "in_" + name + "_";
    s.signal(p + "has", "", "a " + name + " sample was delivered", &d.has, SignalFormat::kFlag);
    s.signal(p + "stamp", "s", "its stamp", &d.stamp, SignalFormat::kExact);
    s.signal(p + "x", "m", "its position", &d.x, SignalFormat::kExact);
    s.signal(p + "v", "m/s", "its velocity", &d.v, SignalFormat::kExact);
    s.signal(p + "force", "N", "its measured force", &d.force, SignalFormat::kExact);
    s.signal(p + "has_command", "", "it echoes a command", &d.has_command, SignalFormat::kFlag);
    s.signal(p + "command_seq", "", "the echoed command's sequence", &d.seq, SignalFormat::kExact);
    s.signal(p + "command_sent_at", "s", "the echoed command's send stamp", &d.sent_at,
             SignalFormat::kExact);
    s.signal(p + "command_applied_at", "s", "when the device applied it", &d.applied_at,
             SignalFormat::kExact);
  }

  double refused_ = 0.0, frozen_ = 0.0, suspend_ = std::numeric_limits<double>::quiet_NaN();
  Device master_, slave_;
};

}  // namespace tether
