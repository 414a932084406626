#include "runtime/dds/security_access.h"

#include <algorithm>

#include "runtime/dds/participant_app.h"
#include "runtime/graph/graph.h"

namespace tether::dds {
namespace {

void add(std::vector<std::string>& to, const std::string& topic) {
  if (!topic.empty() && std::find(to.begin(), to.end(), topic) == to.end()) to.push_back(topic);
}

}  // namespace

std::vector<security::ParticipantAccess> participant_access(const runtime::Deployment& d) {
  const runtime::Graph g(d);
  const std::string& health = d.dds.topic("health");
  std::vector<security::ParticipantAccess> out(g.nodes().size());
  security::ParticipantAccess monitor{kMonitorParticipant, {}, {health}};
  security::ParticipantAccess soak{kSoakParticipant, {}, {health}};
  for (std::size_t n = 0; n < g.nodes().size(); ++n) {
    const runtime::GraphNode& node = g.nodes()[n];
    security::ParticipantAccess& a = out[n];
    a.name = node.name();
    add(a.publish, health);
    add(a.subscribe, health);
    const std::string own = node.channels ? stamps_topic(*node.spec) : signals_topic(*node.spec);
    add(a.publish, own);
    add(monitor.subscribe, own);
    add(soak.subscribe, own);
  }
  for (const runtime::GraphEdge& e : g.edges()) {
    const std::string& source = g.output_topic(e.from, e.spec->from.port);
    add(out[e.from].publish, source);
    add(monitor.subscribe, source);
    if (e.relay != runtime::GraphEdge::kNone) {
      add(out[e.relay].subscribe, source);
      add(out[e.relay].publish, e.topic);
      add(monitor.subscribe, e.topic);
    }
    add(out[e.to].subscribe, e.topic);
  }
  out.push_back(monitor);
  out.push_back(soak);
  return out;
}

std::vector<std::string> instance_names(const runtime::Deployment& d) {
  std::vector<std::string> names;
  for (const auto& c : d.components) names.push_back(c.name);
  return names;
}

void check_security(const runtime::Deployment& d, const std::vector<std::string>& participants) {
  if (d.dds.security_dir.empty() || participants.empty()) return;
  std::vector<security::ParticipantAccess> expected;
  for (security::ParticipantAccess& a : participant_access(d)) {
    if (std::find(participants.begin(), participants.end(), a.name) != participants.end()) {
      expected.push_back(std::move(a));
    }
  }
  security::check_keystore(d.dds.security_dir, expected, d.dds.domain);
}

security::Properties security_properties(const runtime::Deployment& d,
                                         const std::string& participant) {
  if (d.dds.security_dir.empty()) return {};
  return security::participant_properties(d.dds.security_dir, participant);
}

}  // namespace tether::dds
