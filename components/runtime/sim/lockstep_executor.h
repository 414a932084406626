// Runs a deployment's whole graph in one process on simulated time: each tick, every
// instance in phase order receives what reached its inputs (direct connections, or relay
// channels releasing what is due), steps, and hands on what it wrote. Safe mode comes from
// the same port layer as in the DDS host. Deterministic: no clock, no thread, no randomness
// but the seeded faults, so the same deployment gives bit-identical output.
#pragma once

#include <functional>
#include <memory>
#include <vector>

#include "framework/safety.h"
#include "runtime/config/deployment.h"
#include "runtime/graph/graph.h"
#include "runtime/record/layout.h"
#include "runtime/record/metrics.h"
#include "runtime/record/row_assembler.h"
#include "runtime/record/run_result.h"

namespace tether::runtime {

// A fault on a component instance, as a soak schedules them: killed (its process gone: it
// neither steps nor sends, a relay loses what it held) and restarted after `duration_s` from
// what it last recorded (Component::resume), or muted (it steps, but nothing it sends gets
// out) for `duration_s`.
struct ComponentFault {
  std::string instance;
  bool mute = false;
  double at_s = 0.0;
  double duration_s = 0.0;
};

class LockstepExecutor {
 public:
  // Builds the graph; refuses one that holds a real-time-only component, naming it.
  explicit LockstepExecutor(const Deployment& deployment);
  // It keeps a reference to the deployment: a temporary would dangle.
  explicit LockstepExecutor(Deployment&&) = delete;
  ~LockstepExecutor();
  // Runs for the deployment's duration, or until divergence. Each row goes to `sink` when
  // given (the recorder, or a test).
  SimResult run(const std::function<void(const RecordRow&)>& sink = {});
  // Before run(): throws DeploymentError for an instance the graph does not have.
  void add_fault(const ComponentFault& f);

  // During run() (from a row sink): whether instance `node` is in safe mode, or down.
  bool safe_or_down(std::size_t node) const {
    return state_[node] == State::kDown || safety_[node]->safe();
  }

  const RecordingLayout& layout() const { return *layout_; }
  Graph& graph() { return graph_; }

 private:
  enum class State { kUp, kDown, kMuted };
  void connect();
  void apply_faults(long k, double t);
  void set_state(std::size_t n, State s, double t);
  void restart(std::size_t n, double t);
  bool recorded(std::size_t n) const;
  void initial_outputs();
  void step_node(std::size_t n, long k, double t, bool last);
  const char* divergence(const double* row, bool& finite_out) const;
  void collect(SimResult& res) const;

  const Deployment& d_;
  Graph graph_;
  std::unique_ptr<RecordingLayout> layout_;
  std::vector<std::unique_ptr<fw::Link>> links_;
  std::vector<std::vector<std::size_t>> in_links_;   // per node: links into it
  std::vector<std::vector<std::size_t>> out_links_;  // per node: links out of it
  std::vector<std::vector<std::size_t>> origins_;    // per node, per input: producer node
  std::vector<std::unique_ptr<fw::Safety>> safety_;
  std::vector<std::vector<fw::InputCondition>> conditions_;
  std::vector<ComponentFault> faults_;
  std::vector<State> state_;
  std::vector<bool> in_recording_;  // a node whose bounded signals the recording holds
  std::vector<long> last_step_;     // per node: its last tick stepped
  // Per node: what its dead incarnations counted (safe episodes, the component's counters).
  std::vector<std::uint64_t> dead_episodes_;
  std::vector<fw::Counters> dead_counters_;
};

}  // namespace tether::runtime
