#include "runtime/soak/fault_attribution.h"

#include <algorithm>

namespace tether::soak {

std::vector<SafeEpisode> safe_episodes(const std::vector<char>& unsafe, double period) {
  std::vector<SafeEpisode> out;
  for (std::size_t k = 0; k < unsafe.size();) {
    if (!unsafe[k]) {
      ++k;
      continue;
    }
    std::size_t e = k;
    while (e < unsafe.size() && unsafe[e]) ++e;
    out.push_back({static_cast<double>(k) * period, static_cast<double>(e) * period});
    k = e;
  }
  return out;
}

namespace {

// When fault j fired: the launcher's stamp for its own faults, the schedule for the relay's
// (and for a launcher fault that never fired).
double fired_at(const std::vector<SoakFault>& faults, std::size_t j, const FiredFaults& fired) {
  const auto it = fired.find(j);
  return faults[j].site != FaultSite::kRelay && it != fired.end() ? it->second.at_s
                                                                  : faults[j].at_s;
}

}  // namespace

Attribution attribute(const std::vector<SoakFault>& faults, std::size_t i, const FiredFaults& fired,
                      const std::vector<SafeEpisode>& episodes, double period) {
  const SoakFault& f = faults[i];
  Attribution a;
  a.fired_at_s = fired_at(faults, i, fired);
  a.end_s = std::max(f.end_s(), a.fired_at_s + f.duration_s);
  const double end = a.end_s;
  const double limit = end + f.recover_within_s;
  const double stamp_slack = 2.0 * period;
  double next_fault = 1e300;
  for (std::size_t j = i + 1; j < faults.size(); ++j) {
    next_fault = std::min(next_fault, fired_at(faults, j, fired) - stamp_slack);
  }
  a.recovered_at_s = end;
  for (const SafeEpisode& e : episodes) {
    if (e.to_s < a.fired_at_s || e.from_s > limit || e.from_s >= next_fault) continue;
    if (!a.engaged) a.engaged_at_s = std::max(e.from_s, a.fired_at_s);
    a.engaged = true;
    a.recovered_at_s = std::max(a.recovered_at_s, e.to_s);
    if (e.to_s > limit) a.ongoing = true;
  }
  a.recovery_s = std::max(0.0, a.recovered_at_s - end);
  return a;
}

}  // namespace tether::soak
