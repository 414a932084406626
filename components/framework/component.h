// The component contract. A component is a class with
//   - a Params struct declared once (framework/params.h),
//   - typed input and output ports and signals, declared in its constructor through Setup,
//   - a real-time-safe step(): no allocation, no logging, no exceptions,
// registered by kind name with one line (framework/registry.h). The same object runs in the
// lockstep simulator and in its own DDS participant; only the host differs.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace tether::fw {

struct Tick {
  long k = 0;
  double t = 0.0;           // k * period: the tick's nominal time on this component's clock
  bool safe = false;        // the host's verdict from the input policies (port layer)
  double safe_for_s = 0.0;  // how long it has been safe, when it is
  bool last = false;        // the run's final tick
};

// The last complete row an earlier incarnation of this component recorded (signals by name,
// plus "t"), for a process restarted after it died.
struct RecordedState {
  long k = -1;
  double t = 0.0;
  std::map<std::string, double> values;
  double at(const std::string& name, double fallback) const {
    const auto it = values.find(name);
    return it == values.end() ? fallback : it->second;
  }
};

// Named event counts a component reports after the run (summed by name into summary.json).
using Counters = std::vector<std::pair<std::string, std::uint64_t>>;
// Named figures a host asks for between ticks, never on the hot path (a lockstep soak, once a
// simulated minute): checks too costly for every tick, such as recomputing from scratch what
// the step keeps incrementally.
using Diagnostics = std::vector<std::pair<std::string, double>>;

class Component {
 public:
  virtual ~Component() = default;
  // Before tick 0: values of outputs that a consumer reads before this component first steps
  // (a source whose phase comes after its consumer's). Default: none.
  virtual void initial_outputs() {}
  virtual void step(const Tick& tick) = 0;
  // A restarted process: continue from what the dead one recorded. Default: start afresh.
  virtual void resume(const RecordedState& /*last*/) {}
  // The round trip of the link this component looks across, as it knows it now [s]; 0 when it
  // knows none. Its liveness watches allow that much silence (framework/safety.h, AgeBound):
  // a controller returns what it measures, a device what its controller's commands carry.
  // Read once a tick, before the step: no allocation, no logging.
  virtual double link_round_trip_s() const { return 0.0; }
  virtual Counters counters() const { return {}; }
  virtual Diagnostics diagnose() const { return {}; }
};

}  // namespace tether::fw
