// Runs all six components in one process on simulated time, in a fixed order per tick:
// devices integrate up to t_k and publish, the relay forwards what is due, the controller
// steps, the relay takes its command, then operator and environment publish for the next
// interval (the one-sample coupling rule of the architecture). Deterministic: no clock, no
// thread, no randomness, so the same deployment gives bit-identical output.
#pragma once

#include <functional>
#include <optional>

#include "runtime/deployment.h"
#include "runtime/metrics.h"
#include "runtime/recorder.h"

namespace tether::runtime {

struct SimResult {
  double simulated_s = 0.0;
  bool diverged = false;
  std::optional<double> diverged_at_s;
  std::string divergence_reason;
  TrackingMetrics metrics;
  std::uint64_t ticks = 0;
  std::uint64_t controller_held = 0;      // ticks with no new measurement
  std::uint64_t stamp_non_monotonic = 0;  // m_k clamps
  std::uint64_t stamp_from_future = 0;
  std::uint64_t rejected_out_of_order = 0;  // commands devices refused
  std::uint64_t singular_input_holds = 0;   // |det B_R| too small
  std::uint64_t relay_overflows = 0;
  std::uint64_t ticks_missing = 0;  // run: ticks some component did not record
};

class LockstepExecutor {
 public:
  explicit LockstepExecutor(const Deployment& deployment);
  // Runs for the deployment's duration, or until divergence. Each row goes to `sink` when
  // given (the recorder, or a test).
  SimResult run(const std::function<void(const RecordRow&)>& sink = {});

 private:
  const Deployment& d_;
};

}  // namespace tether::runtime
