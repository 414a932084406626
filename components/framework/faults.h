// Network faults a relay injects on a schedule: loss (random or in bursts), duplicates,
// reordering, delay spikes, a delay that falls faster than time, and blackouts. They act on
// the relay's delay channels (framework/delay_channel.h), so the lockstep simulator and the
// distributed relay run the very same faults. Each random decision is a hash of the seed, the
// channel, the fault and the sample's producer tick: a lockstep run is bit-for-bit repeatable
// with faults too, and a distributed relay makes the same decision on every sample it
// receives, whatever it missed before (a sample the network lost changes nothing else).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <cstddef>

namespace tether::fw {

enum class FaultKind : std::uint8_t {
  kLoss,       // each sample lost with `probability`
  kBurstLoss,  // everything lost for `burst_s` out of every `every_s`
  kDuplicate,  // each sample delivered twice with `probability`, the copy `after_s` later
  kReorder,    // each sample held back by `by_s` with `probability`: later ones overtake it
  kSpike,      // the delay each sample sees is multiplied by `factor`
  kFastFall,   // extra delay rises at `rise_rate` to `peak_s`, then falls at `rate` >= 1
  kBlackout,   // nothing delivered (by arrival time) during the fault
};

const char* fault_kind_name(FaultKind k);
// The kinds' names, for errors listing the choices.
const std::vector<std::string>& relay_fault_kind_names();
bool relay_fault_kind(const std::string& name, FaultKind& out);

struct RelayFault {
  FaultKind kind = FaultKind::kLoss;
  double at_s = 0.0;
  double duration_s = 0.0;         // for kFastFall derived from peak_s, rise_rate and rate
  std::uint64_t channels = ~0ULL;  // bit i: the relay's channel i
  double probability = 0.0;        // loss, duplicate, reorder
  double burst_s = 0.0;            // burst loss
  double every_s = 0.0;            // burst loss
  double after_s = 1e-3;           // duplicate
  double by_s = 0.0;               // reorder
  double factor = 1.0;             // spike
  double peak_s = 0.0;             // fast fall
  double rise_rate = 0.5;          // fast fall, < 1
  double rate = 1.0;               // fast fall, >= 1
  double end_s() const { return at_s + duration_s; }
  bool on(std::size_t ch) const { return ch < 64 && ((channels >> ch) & 1u); }
  // Extra delay of the fast fall for a sample sent at ingress (0 outside the fault).
  double fast_fall_extra(double ingress) const;
  void validate() const;  // throws ParamError (keys relative to the fault)
};

// What happened to the samples the faults touched, per kind.
struct FaultCounters {
  std::uint64_t lost = 0;
  std::uint64_t burst_lost = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t reordered = 0;
  std::uint64_t spiked = 0;
  std::uint64_t fast_fall = 0;
  std::uint64_t blacked_out = 0;
  std::uint64_t of(FaultKind k) const;
};

// The name of a kind's counter ("lost" for loss, ...): the relay records each as its signal
// "fault.<name>", the evidence a soak checks that the fault acted.
const char* fault_counter_name(FaultKind k);
constexpr FaultKind kAllFaultKinds[] = {
    FaultKind::kLoss,  FaultKind::kBurstLoss, FaultKind::kDuplicate, FaultKind::kReorder,
    FaultKind::kSpike, FaultKind::kFastFall,  FaultKind::kBlackout};

// Applies a schedule to samples at ingress. Allocation-free after construction.
class FaultInjector {
 public:
  FaultInjector(std::vector<RelayFault> faults, std::uint64_t seed, std::size_t channels);

  // For the sample of producer tick `tick` entering channel ch at ingress with nominal egress:
  // returns how many copies to hold (0: lost, 1, or 2: duplicated) and adjusts egress (and the
  // copy's egress).
  int apply(std::size_t ch, double ingress, long tick, double& egress, double& copy_egress);
  const FaultCounters& counters() const { return counters_; }
  const FaultCounters& counters(std::size_t ch) const { return per_channel_[ch]; }
  bool empty() const { return faults_.empty(); }

 private:
  // The draw of fault `fault` on channel ch for the sample of `tick`, in [0, 1).
  double uniform(std::size_t ch, std::size_t fault, long tick) const;
  void count(std::size_t ch, std::uint64_t FaultCounters::*which);

  std::vector<RelayFault> faults_;
  std::vector<std::uint64_t> seeds_;  // per channel
  FaultCounters counters_;
  std::vector<FaultCounters> per_channel_;
};

}  // namespace tether::fw
