#include "runtime/graph/graph.h"

#include <spdlog/sinks/stdout_color_sinks.h>

#include <algorithm>
#include <cstring>
#include <numeric>

#include "model/delay_profile.h"
#include "runtime/config/yaml_reader.h"

namespace tether::runtime {
namespace {

std::shared_ptr<spdlog::logger> logger_for(const std::string& name) {
  auto log = spdlog::get(name);
  if (!log) {
    log = spdlog::stderr_color_mt(name);
    log->set_pattern("[%n] %l: %v");
  }
  return log;
}

bool is_relay(const InstanceSpec& spec) {
  return spec.params && spec.params->clone()->channel_settings() != nullptr;
}

template <class Port>
std::string port_names(const std::vector<std::unique_ptr<Port>>& ports) {
  std::string s;
  for (const auto& p : ports) s += (s.empty() ? "" : ", ") + p->name();
  return s.empty() ? "none" : s;
}

}  // namespace

void fail_at(const Deployment& d, int line, const std::string& key, const std::string& message) {
  throw DeploymentError(d.source_path + (line > 0 ? ":" + std::to_string(line) : "") + ": " + key +
                        ": " + message);
}

Graph::Graph(const Deployment& d, const std::string& keep) : d_(d) {
  nodes_.resize(d.components.size());
  topics_.resize(d.components.size());
  // Everything but the relays first: a relay's channels take the phases of what they join.
  for (std::size_t i = 0; i < d.components.size(); ++i) {
    nodes_[i].spec = &d.components[i];
    nodes_[i].params = d.components[i].params->clone();
    if (!is_relay(d.components[i])) build_node(d.components[i], nodes_[i]);
  }
  for (const ConnectionSpec& c : d.connections) resolve(c);
  for (std::size_t i = 0; i < d.components.size(); ++i) {
    if (is_relay(d.components[i])) build_node(d.components[i], nodes_[i]);
  }
  add_channels();
  check_inputs();
  schedule();
  if (!keep.empty()) {
    for (auto& n : nodes_) {
      if (n.name() != keep) n.component.reset();  // built to check; its ports stay known
    }
  }
}

void Graph::build_node(const InstanceSpec& spec, GraphNode& node) {
  node.kind = fw::Registry::instance().find(spec.kind);
  if (!node.kind) fail_at(d_, spec.line, spec.key + ".kind", "unknown kind '" + spec.kind + "'");
  node.setup = std::make_unique<fw::Setup>(spec.name, d_.period_s, logger_for(spec.name), d_.axes);
  try {
    node.component = node.kind->create(*node.params, *node.setup);
  } catch (const ParamError& e) {
    fail_at(d_, spec.line, spec.key + "." + e.key(), e.what());
  } catch (const std::exception& e) {
    fail_at(d_, spec.line, spec.key, e.what());
  }
  node.channels = dynamic_cast<fw::ChannelHost*>(node.component.get());
  node.phase = spec.phase >= 0.0 ? spec.phase : node.setup->phase();
}

std::size_t Graph::index(const std::string& instance) const {
  for (std::size_t i = 0; i < d_.components.size(); ++i) {
    if (d_.components[i].name == instance) return i;
  }
  return GraphEdge::kNone;
}

const std::string& Graph::output_topic(std::size_t node, const std::string& port) const {
  for (const auto& [p, t] : topics_[node]) {
    if (p == port) return t;
  }
  static const std::string none;
  return none;
}

void Graph::resolve(const ConnectionSpec& c) {
  GraphEdge e;
  e.spec = &c;
  const auto instance = [&](const PortRef& r, const char* end) {
    const std::size_t i = index(r.instance);
    if (i == GraphEdge::kNone) {
      std::string names;
      for (const auto& x : d_.components) names += (names.empty() ? "" : ", ") + x.name;
      fail_at(d_, c.line, c.key + "." + end,
              "'" + r.instance + "' is not a component (components: " + names + ")");
    }
    if (is_relay(d_.components[i])) {
      fail_at(d_, c.line, c.key + "." + end,
              "'" + r.instance + "' is a relay: route a connection through it with via:");
    }
    return i;
  };
  e.from = instance(c.from, "from");
  e.to = instance(c.to, "to");
  e.out = nodes_[e.from].setup->find_output(c.from.port);
  if (!e.out) {
    fail_at(d_, c.line, c.key + ".from",
            "'" + c.from.text() + "': no such output (outputs of " + c.from.instance + ": " +
                port_names(nodes_[e.from].setup->outputs()) + ")");
  }
  e.in = nodes_[e.to].setup->find_input(c.to.port);
  if (!e.in) {
    fail_at(d_, c.line, c.key + ".to",
            "'" + c.to.text() + "': no such input (inputs of " + c.to.instance + ": " +
                port_names(nodes_[e.to].setup->inputs()) + ")");
  }
  if (std::strcmp(e.out->type(), e.in->type()) != 0) {
    fail_at(d_, c.line, c.key,
            "type mismatch: " + c.from.text() + " writes " + e.out->type() + ", " + c.to.text() +
                " reads " + e.in->type());
  }
  for (const GraphEdge& x : edges_) {
    if (x.in == e.in) {
      fail_at(d_, c.line, c.key + ".to",
              "'" + c.to.text() + "' is already connected (" + x.spec->key + ", from " +
                  x.spec->from.text() + ")");
    }
  }
  e.same_tick = nodes_[e.from].phase < nodes_[e.to].phase;
  auto& own = topics_[e.from];
  const auto spec_topic = d_.components[e.from].topics.find(c.from.port);
  const std::string out_topic = spec_topic != d_.components[e.from].topics.end()
                                    ? spec_topic->second
                                    : "tether/" + c.from.instance + "/" + c.from.port;
  if (std::none_of(own.begin(), own.end(), [&](const auto& p) { return p.first == c.from.port; })) {
    own.emplace_back(c.from.port, out_topic);
  }
  if (c.via.empty()) {
    e.topic = out_topic;
  } else {
    e.relay = index(c.via);
    if (e.relay == GraphEdge::kNone || !is_relay(d_.components[e.relay])) {
      fail_at(d_, c.line, c.key + ".via", "'" + c.via + "' is not a relay component");
    }
    e.topic = c.topic.empty() ? "tether/" + c.via + "/" + c.channel : c.topic;
    fw::ChannelSettings* cs = nodes_[e.relay].params->channel_settings();
    for (const fw::ChannelConfig& x : cs->channels) {
      if (x.name == c.channel) {
        fail_at(d_, c.line, c.key + ".channel",
                "relay '" + c.via + "' already has a channel '" + c.channel + "'");
      }
    }
    cs->channels.push_back({c.channel, c.delay.profile, c.delay.description, nodes_[e.from].phase,
                            nodes_[e.to].phase});
  }
  edges_.push_back(e);
}

void Graph::add_channels() {
  // The relays were built after resolve(): give each its channels' indices, in the order
  // the connections list them (the order their fault draws are seeded in).
  std::vector<std::size_t> count(nodes_.size(), 0);
  for (GraphEdge& e : edges_) {
    if (e.relay == GraphEdge::kNone) continue;
    e.channel = count[e.relay]++;
    const fw::ChannelHost* host = nodes_[e.relay].channels;
    if (!host || e.channel >= host->channel_count() ||
        host->settings().channels[e.channel].name != e.spec->channel) {
      fail_at(d_, e.spec->line, e.spec->key + ".via",
              "relay '" + e.spec->via + "' was not given this channel (a loader bug)");
    }
    e.capacity = host->settings().capacity;
  }
}

void Graph::check_inputs() const {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    const GraphNode& n = nodes_[i];
    for (const auto& in : n.setup->inputs()) {
      const bool wired = std::any_of(edges_.begin(), edges_.end(),
                                     [&](const GraphEdge& e) { return e.in == in.get(); });
      if (!wired && !in->is_optional()) {
        fail_at(d_, n.spec->line, n.spec->key,
                "input '" + in->name() + "' (" + in->type() + ") is not connected");
      }
    }
  }
}

double Graph::channel_spread(const GraphEdge& e) const {
  if (e.relay == GraphEdge::kNone) return 0.0;
  const model::ProfileExtremes x =
      model::sample_extremes(*e.spec->delay.profile, 0.0, d_.duration_s, d_.period_s);
  return x.max_value - x.min_value;
}

std::vector<fw::AgeBound> Graph::input_max_ages(std::size_t node) const {
  const auto& inputs = nodes_[node].setup->inputs();
  std::vector<fw::AgeBound> out;
  for (const auto& in : inputs) {
    const fw::InputPolicy& p = in->policy();
    fw::AgeBound b{p.max_age_s, 0.0};
    if (p.max_age_s == fw::InputPolicy::kDeployment) {
      b.base_s = d_.dds.max_input_age_s;
      for (const GraphEdge& e : edges_) {
        if (e.in == in.get()) b.base_s += channel_spread(e);
      }
      if (p.is_watch()) b.follow_cap_s = d_.dds.max_input_age_cap_s;
    }
    out.push_back(b);
  }
  return out;
}

void Graph::schedule() {
  order_.resize(nodes_.size());
  std::iota(order_.begin(), order_.end(), 0);
  std::stable_sort(order_.begin(), order_.end(), [this](std::size_t a, std::size_t b) {
    return nodes_[a].phase < nodes_[b].phase;
  });
}

}  // namespace tether::runtime
