#include "runtime/sim/lockstep_executor.h"

#include <cmath>
#include <string>

namespace tether::runtime {

LockstepExecutor::LockstepExecutor(const Deployment& deployment)
    : d_(deployment), graph_(deployment) {
  for (const GraphNode& n : graph_.nodes()) {
    if (n.setup->is_realtime_only()) {
      fail_at(d_, n.spec->line, n.spec->key,
              "kind " + n.spec->kind +
                  " is real-time only (it drives hardware): `tether sim` "
                  "cannot run this graph; run it with `tether run`");
    }
  }
  layout_ = std::make_unique<RecordingLayout>(d_, graph_);
  connect();
  state_.assign(graph_.nodes().size(), State::kUp);
  dead_episodes_.assign(graph_.nodes().size(), 0);
  dead_counters_.assign(graph_.nodes().size(), {});
  in_recording_.assign(graph_.nodes().size(), false);
  for (const Column& c : layout_->columns()) {
    if (c.source == Column::Source::kSignal && c.limit != fw::SignalLimit::kNone) {
      in_recording_[c.node] = true;
    }
  }
}

void LockstepExecutor::add_fault(const ComponentFault& f) {
  if (graph_.index(f.instance) == GraphEdge::kNone) {
    fail_at(d_, 0, "faults", "'" + f.instance + "' is not a component of the deployment");
  }
  faults_.push_back(f);
}

void LockstepExecutor::set_state(std::size_t n, State s, double t) {
  const GraphNode& node = graph_.nodes()[n];
  if (node.channels) {
    // A relay's channels are the links routed through it.
    for (std::size_t i = 0; i < graph_.edges().size(); ++i) {
      if (graph_.edges()[i].relay != n) continue;
      links_[i]->set_down(s == State::kDown);
      links_[i]->set_muted(s == State::kMuted);
    }
  }
  if (state_[n] == State::kDown && s != State::kDown) restart(n, t);
  state_[n] = s;
}

// A new process at t: the component built afresh on the same ports (their wiring stays),
// resumed from what the dead one recorded (its signals as its last step left them). What a
// relay released to it while it was down is gone; what the relay still holds arrives when
// due, as the relay sends it to whoever subscribes then. A direct producer's latest sample
// is the one the new process waits for before its first tick (the DDS host does the same).
void LockstepExecutor::restart(std::size_t n, double t) {
  GraphNode& node = graph_.nodes()[n];
  // What the dead incarnation counted stays in the run's totals.
  dead_episodes_[n] += safety_[n]->episodes();
  for (const auto& c : node.component->counters()) dead_counters_[n].push_back(c);
  fw::RecordedState last;
  for (const auto& sig : node.setup->signals()) last.values[sig.name] = *sig.value;
  last.k = last_step_[n];
  last.t = static_cast<double>(last_step_[n]) * d_.period_s;
  const bool recorded_once = last_step_[n] >= 0;  // killed before its first step: start afresh
  node.setup->begin_rebind();
  std::unique_ptr<fw::Component> fresh = node.kind->create(*node.params, *node.setup);
  node.setup->end_rebind();
  node.component = std::move(fresh);
  node.channels = dynamic_cast<fw::ChannelHost*>(node.component.get());
  for (std::size_t i = 0; node.channels && i < graph_.edges().size(); ++i) {
    const GraphEdge& e = graph_.edges()[i];
    if (e.relay == n) links_[i]->rebind(node.channels->channel(e.channel));
  }
  if (recorded_once) node.component->resume(last);
  for (std::size_t li : in_links_[n]) links_[li]->discard_due(t - 0.5 * d_.period_s);
  for (const auto& in : node.setup->inputs()) in->forget();
  safety_[n] = std::make_unique<fw::Safety>(node.setup->inputs(), graph_.input_max_ages(n),
                                            d_.period_s, node.setup->logger());
}

void LockstepExecutor::apply_faults(long k, double t) {
  (void)k;
  for (std::size_t n = 0; n < state_.size(); ++n) {
    State want = State::kUp;
    for (const ComponentFault& f : faults_) {
      if (f.instance != graph_.nodes()[n].name()) continue;
      if (t >= f.at_s - 1e-12 && t < f.at_s + f.duration_s - 1e-12) {
        want = f.mute ? State::kMuted : State::kDown;
      }
    }
    if (want != state_[n]) set_state(n, want, t);
  }
}

bool LockstepExecutor::recorded(std::size_t n) const {
  return !(in_recording_[n] && state_[n] == State::kDown);
}

LockstepExecutor::~LockstepExecutor() = default;

void LockstepExecutor::connect() {
  auto& nodes = graph_.nodes();
  in_links_.assign(nodes.size(), {});
  out_links_.assign(nodes.size(), {});
  origins_.assign(nodes.size(), {});
  conditions_.assign(nodes.size(), {});
  for (std::size_t n = 0; n < nodes.size(); ++n) {
    const auto& inputs = nodes[n].setup->inputs();
    origins_[n].assign(inputs.size(), GraphEdge::kNone);
    conditions_[n].assign(inputs.size(), {});
    safety_.push_back(std::make_unique<fw::Safety>(inputs, graph_.input_max_ages(n), d_.period_s,
                                                   nodes[n].setup->logger()));
  }
  for (const GraphEdge& e : graph_.edges()) {
    fw::DelayChannel* ch = nullptr;
    std::size_t capacity = 8;
    if (e.relay != GraphEdge::kNone) {
      ch = &nodes[e.relay].channels->channel(e.channel);
      capacity = nodes[e.relay].channels->settings().capacity;
    }
    in_links_[e.to].push_back(links_.size());
    out_links_[e.from].push_back(links_.size());
    links_.push_back(e.out->link_to(*e.in, ch, capacity));
    const auto& inputs = nodes[e.to].setup->inputs();
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      if (inputs[i].get() == e.in) origins_[e.to][i] = e.from;
    }
  }
}

void LockstepExecutor::initial_outputs() {
  for (std::size_t n = 0; n < graph_.nodes().size(); ++n) {
    GraphNode& node = graph_.nodes()[n];
    node.component->initial_outputs();
    for (std::size_t li : out_links_[n]) links_[li]->take(0.0, fw::SampleHeader{-1, false, 0.0});
    for (const auto& out : node.setup->outputs()) out->taken();
  }
}

void LockstepExecutor::step_node(std::size_t n, long k, double t, bool last) {
  if (state_[n] == State::kDown) {
    for (std::size_t li : in_links_[n]) links_[li]->discard_due(t);
    return;
  }
  GraphNode& node = graph_.nodes()[n];
  last_step_[n] = k;
  const auto& inputs = node.setup->inputs();
  for (const auto& in : inputs) in->begin_tick(t);
  for (std::size_t li : in_links_[n]) links_[li]->deliver(t);
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const std::size_t o = origins_[n][i];
    conditions_[n][i].producer_safe = o != GraphEdge::kNone && safety_[o]->safe();
  }
  const bool safe = safety_[n]->update(t, conditions_[n].data(), nullptr, last,
                                       node.component->link_round_trip_s());
  node.component->step(fw::Tick{k, t, safe, safety_[n]->safe_for_s(t), last});
  const fw::SampleHeader h{k, safe, t};
  if (state_[n] != State::kMuted) {
    for (std::size_t li : out_links_[n]) links_[li]->take(t, h);
  }
  for (const auto& out : node.setup->outputs()) out->taken();
}

const char* LockstepExecutor::divergence(const double* row, bool& finite) const {
  const auto& cols = layout_->columns();
  const double xmax = d_.divergence.max_position_m;
  const double umax = d_.divergence.max_command_n;
  finite = true;
  bool x_out = false, u_out = false;
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (cols[i].limit == fw::SignalLimit::kNone) continue;
    const double v = row[i];
    finite = finite && std::isfinite(v);
    if (cols[i].limit == fw::SignalLimit::kPosition) x_out = x_out || std::abs(v) > xmax;
    if (cols[i].limit == fw::SignalLimit::kCommand) u_out = u_out || std::abs(v) > umax;
  }
  if (!finite) return "non-finite state or command";
  if (u_out) return "command";
  if (x_out) return "position";
  return nullptr;
}

SimResult LockstepExecutor::run(const std::function<void(const RecordRow&)>& sink) {
  SimResult res;
  RowAssembler assembler(*layout_, d_);
  MetricsAccumulator metrics(*layout_, d_);
  std::vector<double> row(layout_->size(), 0.0);
  const auto& nodes = graph_.nodes();
  const auto signal = [&nodes](std::size_t n, std::size_t s) {
    return *nodes[n].setup->signals()[s].value;
  };
  initial_outputs();
  last_step_.assign(nodes.size(), -1);
  const long steps = d_.ticks();
  for (long k = 0; k <= steps; ++k) {
    const double t = static_cast<double>(k) * d_.period_s;
    if (!faults_.empty()) apply_faults(k, t);
    for (std::size_t n : graph_.order()) step_node(n, k, t, k == steps);
    bool complete = true;
    for (std::size_t n = 0; n < nodes.size(); ++n) complete = complete && recorded(n);
    if (!complete) {
      // As a distributed run's merge does: a tick a dead device or controller did not record.
      ++res.ticks_missing;
      continue;
    }
    assembler.fill(t, signal, row.data());
    if (sink) sink(RecordRow{layout_.get(), row.data()});
    metrics.add(row.data());
    res.ticks = static_cast<std::uint64_t>(k + 1);
    res.simulated_s = t;
    bool finite = true;
    if (const char* why = divergence(row.data(), finite)) {
      res.diverged = true;
      res.diverged_at_s = t;
      const std::string w = why;
      res.divergence_reason = !finite ? w
                              : w == "command"
                                  ? "|u| > " + std::to_string(d_.divergence.max_command_n) + " N"
                                  : "|x| > " + std::to_string(d_.divergence.max_position_m) + " m";
      break;
    }
  }
  res.metrics = metrics.metrics();
  collect(res);
  return res;
}

void LockstepExecutor::collect(SimResult& res) const {
  for (std::size_t n = 0; n < graph_.nodes().size(); ++n) {
    const GraphNode& node = graph_.nodes()[n];
    fw::Counters all = node.component->counters();
    if (!dead_counters_.empty()) {
      all.insert(all.end(), dead_counters_[n].begin(), dead_counters_[n].end());
      res.safe_episodes += dead_episodes_[n];
    }
    for (const auto& [name, count] : all) {
      if (name == "measurement_held") res.controller_held += count;
      if (name == "stamp_non_monotonic") res.stamp_non_monotonic += count;
      if (name == "stamp_from_future") res.stamp_from_future += count;
      if (name == "commands_rejected_out_of_order") res.rejected_out_of_order += count;
      if (name == "singular_input_holds") res.singular_input_holds += count;
    }
    for (const auto& in : node.setup->inputs()) res.relay_overflows += in->overflowed();
    res.safe_episodes += safety_[n]->episodes();
  }
  for (const auto& l : links_) res.relay_overflows += l->overflowed();
}

}  // namespace tether::runtime
