// Safe mode in the port layer, one implementation for both hosts. Each tick the host reports
// what it knows of each input (fresh data, whether the producer is in safe mode, and what only
// DDS can see: liveliness lost, a missed deadline); this decides whether the component steps
// in safe mode, counts the episodes and logs each transition once (never every period).
#pragma once

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "framework/port.h"

namespace tether::fw {

// An input's staleness bound as the host resolved it. A liveness watch across a link
// (InputPolicy::watch with the deployment's bound) follows the link's round trip: silence up to
// that round trip, never less than base_s nor more than follow_cap_s, is what the link already
// imposes and not a dead peer. Every other input keeps base_s (follow_cap_s 0).
struct AgeBound {
  double base_s = InputPolicy::kNever;
  double follow_cap_s = 0.0;
  double at(double round_trip_s) const {
    const double rt = round_trip_s > 0.0 ? std::min(round_trip_s, follow_cap_s) : 0.0;
    return std::max(base_s, rt);
  }
};

// What the host saw of one input this tick, beyond the port's own data.
struct InputCondition {
  bool producer_safe = false;  // the producer (origin, through relays) is in safe mode
  bool lost = false;           // liveliness lost, not yet spoken again (DDS)
  bool late = false;           // missed its deadline, no sample since (DDS, when enabled)
};

class Safety {
 public:
  // `bounds[i]`: input i's bound, as the host resolved it (framework/port.h, kDeployment).
  Safety(const std::vector<std::unique_ptr<InputPort>>& inputs, const std::vector<AgeBound>& bounds,
         double period_s, std::shared_ptr<spdlog::logger> log);

  // After the inputs of tick t were delivered. `own` is the host's own reason (divergence),
  // or nullptr. `round_trip_s`: the link's round trip as the component last knew it
  // (Component::link_round_trip_s), which the watches follow. `on_time`: this tick began
  // within a period of its deadline. A tick that did not is the consumer catching up after it
  // was itself held off the CPU: the silence it finds then overlaps its own absence and says
  // nothing of the producer, so it does not count toward staleness (it does toward the
  // recorded age). A producer dead while the consumer keeps its schedule is seen as before;
  // one dead while the consumer never does is seen by lost liveliness. On the run's final tick
  // no new episode starts: the others are finishing. Allocation-free; logs only on a
  // transition.
  bool update(double t, const InputCondition* conditions, const char* own, bool final_tick,
              double round_trip_s = 0.0, bool on_time = true);

  bool safe() const { return safe_; }
  double safe_for_s(double t) const { return safe_ ? t - since_ : 0.0; }
  std::uint64_t episodes() const { return episodes_; }
  std::size_t inputs() const { return inputs_.size(); }
  double age_s(std::size_t i) const { return inputs_[i].age_s; }
  bool seen(std::size_t i) const { return inputs_[i].seen; }
  double max_age_seen_s(std::size_t i) const { return inputs_[i].max_seen_s; }
  const char* reason() const { return reason_; }

 private:
  struct Guard {
    const InputPort* port = nullptr;
    AgeBound bound;
    bool seen = false;
    double age_s = 0.0;       // since the newest sample came
    double listened_s = 0.0;  // of that, on ticks that began on time: what staleness counts
    double max_seen_s = 0.0;
    // Reasons, written once at configuration time (the loop only points at them).
    std::string stale, producer, lost, late;
  };
  const char* check(const Guard& g, const InputCondition& c, double round_trip_s) const;

  std::vector<Guard> inputs_;
  double period_s_;
  std::shared_ptr<spdlog::logger> log_;
  bool safe_ = false;
  double since_ = 0.0;
  std::uint64_t episodes_ = 0;
  const char* reason_ = nullptr;
};

}  // namespace tether::fw
