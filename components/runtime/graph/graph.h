// A deployment's components instantiated and wired: every instance built from its kind and
// parameters (so its ports and signals are known), every connection resolved to an output and
// an input of the same type, relay channels set up, and the schedule: instances in phase
// order within the tick. A connection from an earlier phase to a later one delivers within the
// tick; from a later (or the same) phase, at the next tick. Every cycle therefore crosses a
// tick boundary: no algebraic loop can be wired.
//
// Both hosts build the same Graph: the lockstep executor runs all of it; a DDS process runs
// one instance of it (`keep`), and has checked the whole wiring first, as every process does.
#pragma once

#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "framework/channel_host.h"
#include "framework/component.h"
#include "framework/registry.h"
#include "framework/safety.h"
#include "framework/setup.h"
#include "runtime/config/deployment.h"

namespace tether::runtime {

struct GraphNode {
  const InstanceSpec* spec = nullptr;
  const fw::KindInfo* kind = nullptr;
  std::unique_ptr<fw::ParamsBase> params;  // a copy: a relay's carries its channels
  std::unique_ptr<fw::Setup> setup;
  std::unique_ptr<fw::Component> component;
  fw::ChannelHost* channels = nullptr;  // a relay
  double phase = 0.0;
  const std::string& name() const { return spec->name; }
};

struct GraphEdge {
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  const ConnectionSpec* spec = nullptr;
  std::size_t from = kNone;  // producer node
  fw::OutputPort* out = nullptr;
  std::size_t to = kNone;  // consumer node
  fw::InputPort* in = nullptr;
  std::size_t relay = kNone;    // via this relay node's channel
  std::size_t channel = kNone;  // index within that relay
  std::size_t capacity = 0;     // the samples that relay's channel holds
  bool same_tick = false;       // producer's phase before the consumer's
  std::string topic;            // the DDS topic the consumer reads
};

class Graph {
 public:
  // Builds every instance and resolves every connection; errors name the file, line and key
  // (DeploymentError). `keep`: the one instance a DDS process hosts; the others are built to
  // check the wiring, then released. Empty: keep all (the lockstep simulator).
  explicit Graph(const Deployment& d, const std::string& keep = "");

  const std::vector<GraphNode>& nodes() const { return nodes_; }
  std::vector<GraphNode>& nodes() { return nodes_; }
  const std::vector<GraphEdge>& edges() const { return edges_; }
  const std::vector<std::size_t>& order() const { return order_; }  // the schedule
  std::size_t index(const std::string& instance) const;             // GraphEdge::kNone if none
  // The topic an output port writes (direct consumers and relays read it).
  const std::string& output_topic(std::size_t node, const std::string& port) const;
  // The instance whose output a sample reaching `edge`'s consumer was first written by.
  std::size_t origin(const GraphEdge& e) const { return e.from; }
  // The staleness bound of each input of `node`, resolved (framework/port.h, kDeployment;
  // framework/safety.h, AgeBound).
  std::vector<fw::AgeBound> input_max_ages(std::size_t node) const;
  // The spread of a channel's delay over the run: its largest minus its smallest value.
  double channel_spread(const GraphEdge& e) const;
  const Deployment& deployment() const { return d_; }

 private:
  void build_node(const InstanceSpec& spec, GraphNode& node);
  void resolve(const ConnectionSpec& c);
  void add_channels();
  void check_inputs() const;
  void schedule();

  const Deployment& d_;
  std::vector<GraphNode> nodes_;
  std::vector<GraphEdge> edges_;
  std::vector<std::size_t> order_;
  std::vector<std::vector<std::pair<std::string, std::string>>> topics_;  // per node: port->topic
};

// "FILE:LINE: KEY: message" as a DeploymentError.
[[noreturn]] void fail_at(const Deployment& d, int line, const std::string& key,
                          const std::string& message);

}  // namespace tether::runtime
