#include "framework/faults.h"

#include <cmath>

#include "common/param_error.h"

namespace tether::fw {

namespace {
// Each kind once: its name in a spec, its counter's name, and the counter.
struct Name {
  FaultKind kind;
  const char* name;
  const char* counter;
  std::uint64_t FaultCounters::*count;
};
constexpr Name kNames[] = {
    {FaultKind::kLoss, "loss", "lost", &FaultCounters::lost},
    {FaultKind::kBurstLoss, "burst_loss", "burst_lost", &FaultCounters::burst_lost},
    {FaultKind::kDuplicate, "duplicate", "duplicated", &FaultCounters::duplicated},
    {FaultKind::kReorder, "reorder", "reordered", &FaultCounters::reordered},
    {FaultKind::kSpike, "spike", "spiked", &FaultCounters::spiked},
    {FaultKind::kFastFall, "fast_fall", "fast_fall", &FaultCounters::fast_fall},
    {FaultKind::kBlackout, "blackout", "blacked_out", &FaultCounters::blacked_out},
};

// splitmix64: tiny, fast, and the same on every platform (std distributions are not).
std::uint64_t next(std::uint64_t& s) {
  std::uint64_t z = (s += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}
}  // namespace

const char* fault_kind_name(FaultKind k) {
  for (const Name& n : kNames) {
    if (n.kind == k) return n.name;
  }
  return "?";
}

std::uint64_t FaultCounters::of(FaultKind k) const {
  for (const Name& n : kNames) {
    if (n.kind == k) return this->*n.count;
  }
  return 0;
}

const char* fault_counter_name(FaultKind k) {
  for (const Name& n : kNames) {
    if (n.kind == k) return n.counter;
  }
  return "?";
}

const std::vector<std::string>& relay_fault_kind_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> v;
    for (const Name& n : kNames) v.emplace_back(n.name);
    return v;
  }();
  return names;
}

bool relay_fault_kind(const std::string& name, FaultKind& out) {
  for (const Name& n : kNames) {
    if (name == n.name) {
      out = n.kind;
      return true;
    }
  }
  return false;
}

double RelayFault::fast_fall_extra(double ingress) const {
  if (kind != FaultKind::kFastFall || ingress < at_s || ingress >= end_s()) return 0.0;
  const double up = peak_s / rise_rate;  // time to reach the peak
  const double s = ingress - at_s;
  return s < up ? rise_rate * s : std::max(0.0, peak_s - rate * (s - up));
}

void RelayFault::validate() const {
  require_non_negative(at_s, "at");
  require(channels != 0, "channels", 0, "must name at least one channel");
  switch (kind) {
    case FaultKind::kLoss:
    case FaultKind::kDuplicate:
    case FaultKind::kReorder:
      require(probability > 0.0 && probability <= 1.0, "probability", probability,
              "must be in (0, 1]");
      break;
    default:
      break;
  }
  if (kind != FaultKind::kFastFall) require_positive(duration_s, "duration");
  switch (kind) {
    case FaultKind::kBurstLoss:
      require_positive(every_s, "every_s");
      require(burst_s > 0.0 && burst_s <= every_s, "burst_s", burst_s, "must be in (0, every_s]");
      break;
    case FaultKind::kDuplicate:
      require_non_negative(after_s, "after_s");
      break;
    case FaultKind::kReorder:
      require_positive(by_s, "by_s");
      break;
    case FaultKind::kSpike:
      require(factor > 1.0, "factor", factor, "must be > 1 (a spike multiplies the delay)");
      break;
    case FaultKind::kFastFall:
      require_positive(peak_s, "peak_s");
      require(rise_rate > 0.0 && rise_rate < 1.0, "rise_rate", rise_rate,
              "must be in (0, 1): the rise itself keeps the order");
      require(rate >= 1.0, "rate", rate,
              "must be >= 1: this fault is a delay falling faster than time");
      break;
    default:
      break;
  }
}

FaultInjector::FaultInjector(std::vector<RelayFault> faults, std::uint64_t seed,
                             std::size_t channels)
    : faults_(std::move(faults)), seeds_(channels), per_channel_(channels) {
  for (std::size_t i = 0; i < seeds_.size(); ++i) seeds_[i] = seed * 4 + i + 1;
}

double FaultInjector::uniform(std::size_t ch, std::size_t fault, long tick) const {
  // splitmix64's finaliser over the channel's seed, the fault and the tick: a hash whose
  // outputs are as uniform as the generator's, one per (fault, sample).
  std::uint64_t s = seeds_[ch] ^ (static_cast<std::uint64_t>(tick) * 0xd1b54a32d192ed03ULL) ^
                    ((fault + 1) * 0x8cb92ba72f3d8dd7ULL);
  return static_cast<double>(next(s) >> 11) * 0x1.0p-53;
}

void FaultInjector::count(std::size_t ch, std::uint64_t FaultCounters::*which) {
  ++(counters_.*which);
  ++(per_channel_[ch].*which);
}

int FaultInjector::apply(std::size_t ch, double ingress, long tick, double& egress,
                         double& copy_egress) {
  int copies = 1;
  double copy_after = 0.0;
  for (std::size_t j = 0; j < faults_.size(); ++j) {
    const RelayFault& f = faults_[j];
    if (!f.on(ch)) continue;
    if (f.kind == FaultKind::kBlackout) continue;  // by arrival time: below
    if (ingress < f.at_s || ingress >= f.end_s()) continue;
    switch (f.kind) {
      case FaultKind::kLoss:
        if (uniform(ch, j, tick) < f.probability) {
          count(ch, &FaultCounters::lost);
          return 0;
        }
        break;
      case FaultKind::kBurstLoss:
        if (std::fmod(ingress - f.at_s, f.every_s) < f.burst_s) {
          count(ch, &FaultCounters::burst_lost);
          return 0;
        }
        break;
      case FaultKind::kDuplicate:
        if (uniform(ch, j, tick) < f.probability) {
          copies = 2;
          copy_after = f.after_s;
          count(ch, &FaultCounters::duplicated);
        }
        break;
      case FaultKind::kReorder:
        if (uniform(ch, j, tick) < f.probability) {
          egress += f.by_s;
          count(ch, &FaultCounters::reordered);
        }
        break;
      case FaultKind::kSpike:
        egress = ingress + f.factor * (egress - ingress);
        count(ch, &FaultCounters::spiked);
        break;
      case FaultKind::kFastFall:
        egress += f.fast_fall_extra(ingress);
        count(ch, &FaultCounters::fast_fall);
        break;
      default:
        break;
    }
  }
  for (const RelayFault& f : faults_) {
    if (f.kind == FaultKind::kBlackout && f.on(ch) && egress >= f.at_s && egress < f.end_s()) {
      count(ch, &FaultCounters::blacked_out);
      return 0;
    }
  }
  copy_egress = egress + copy_after;
  return copies;
}

}  // namespace tether::fw
