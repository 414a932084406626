// Which safe episodes of a soak belong to which fault. An episode (some component in safe
// mode or down) counts for a fault when it ends after the fault fired, begins before the
// fault's end plus its recovery bound, and did not begin after the next fault fired: each
// episode is the latest earlier fault's, and one that straddles a fault's firing is that
// fault's too. The fault has recovered when the last of its episodes ended.
#pragma once

#include <cstddef>
#include <map>
#include <vector>

#include "runtime/soak/soak_spec.h"

namespace tether::soak {

// Ticks [from, to) with some component in safe mode or down, as times.
struct SafeEpisode {
  double from_s = 0.0;
  double to_s = 0.0;
};

// The episodes of a per-tick flag (unsafe[k]: tick k at time k * period).
std::vector<SafeEpisode> safe_episodes(const std::vector<char>& unsafe, double period);

// When the launcher fired fault i (kills and mutes: the time it saw after firing), and
// whether it applied; relay faults fire on the spec's schedule and are not in it.
struct Fired {
  double at_s = 0.0;
  bool applied = false;
};
using FiredFaults = std::map<std::size_t, Fired>;

struct Attribution {
  double fired_at_s = 0.0;
  double end_s = 0.0;    // the fault's end: its schedule, or its firing plus its duration
  bool engaged = false;  // some episode belongs to the fault
  double engaged_at_s = 0.0;
  double recovered_at_s = 0.0;  // the end of its last episode (the fault's end if none)
  double recovery_s = 0.0;      // after the fault's end
  bool ongoing = false;         // an episode of it lasted past the recovery bound
};

// The episodes of fault i of `faults`. A component the launcher killed can have left its last
// row a tick or two before the launcher's stamp: the next fault owns what begins from two
// periods before its stamp on.
Attribution attribute(const std::vector<SoakFault>& faults, std::size_t i, const FiredFaults& fired,
                      const std::vector<SafeEpisode>& episodes, double period);

}  // namespace tether::soak
