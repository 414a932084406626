#include "runtime/config/deployment_dds.h"

#include <arpa/inet.h>

#include <filesystem>

#include "common/param_error.h"
#include "runtime/config/install_paths.h"

namespace tether::runtime {
namespace fs = std::filesystem;

const TopicRole kTopicRoles[] = {
    {"operator_force", "OperatorForce", "tether/operator_force"},
    {"environment_force", "EnvironmentForce", "tether/environment_force"},
    {"master_state", "DeviceState", "tether/master_state"},
    {"slave_state", "DeviceState", "tether/slave_state"},
    {"master_state_delayed", "DeviceState", "tether/master_state_delayed"},
    {"slave_state_delayed", "DeviceState", "tether/slave_state_delayed"},
    {"command", "Command", "tether/command"},
    {"command_to_master", "Command", "tether/command_to_master"},
    {"command_to_slave", "Command", "tether/command_to_slave"},
    {"relay_stamps", "RelayStamp", "tether/relay_stamps"},
    {"telemetry", "SignalFrame", "tether/controller_telemetry"},  // the controller's signals
    {"health", "ComponentHealth", "tether/health"},
};
const std::size_t kTopicRoleCount = sizeof(kTopicRoles) / sizeof(kTopicRoles[0]);

namespace {

int line(const YAML::Node& n) {
  return n.IsDefined() ? n.Mark().line + 1 : 0;
}

}  // namespace

DdsSettings parse_dds(const MapReader& top, const std::string& base_dir, bool hosts_declared,
                      bool graph_form) {
  DdsSettings s;
  if (hosts_declared) s.participant_profile = "lan";
  s.source_file = top.source().file;
  std::string qos = default_qos_file();
  for (const auto& r : kTopicRoles) {
    if (!graph_form || std::string(r.role) == "health")
      s.topics.emplace_back(r.role, r.default_name);
  }
  if (top.has("dds")) {
    const MapReader m = top.map("dds");
    // Line of each key, or -1 when --set gave it (errors then name the --set).
    auto note = [&](const std::string& key) {
      if (!m.has(key)) return;
      bool set = top.source().overridden.count("dds") > 0;
      for (const std::string& o : top.source().overridden) {
        set = set || o == "dds." + key || o.rfind("dds." + key + ".", 0) == 0;
      }
      s.lines.emplace_back("dds." + key, set ? -1 : line(m.yaml()[key]));
    };
    for (const char* k : {"qos_file", "participant_profile", "periodic_profile", "delayed_profile",
                          "event_profile", "monitor_profile", "lockstep_profile"})
      note(k);
    if (m.has("qos_file")) {
      const fs::path p(m.text("qos_file"));
      qos = (p.is_absolute() ? p : fs::path(base_dir) / p).string();
      // Read by the DDS hosts, not here; a run folder keeps a copy all the same, since the
      // resolved deployment names it.
      top.source().files_read.push_back({"dds.qos_file", qos});
    }
    s.participant_profile = m.text_or("participant_profile", s.participant_profile);
    s.interface_address = m.text_or("interface_address", "");
    if (hosts_declared && !s.interface_address.empty()) {
      m.fail("interface_address", "with hosts: declared, each host's address is used instead");
    }
    in_addr a{};
    if (!s.interface_address.empty() && inet_pton(AF_INET, s.interface_address.c_str(), &a) != 1) {
      m.fail("interface_address", "must be an IPv4 address (got '" + s.interface_address + "')");
    }
    s.periodic_profile = m.text_or("periodic_profile", s.periodic_profile);
    s.delayed_profile = m.text_or("delayed_profile", s.delayed_profile);
    s.event_profile = m.text_or("event_profile", s.event_profile);
    s.monitor_profile = m.text_or("monitor_profile", s.monitor_profile);
    s.lockstep_profile = m.text_or("lockstep_profile", s.lockstep_profile);
    const double domain = m.number_or("domain", 0);
    if (domain < 0 || domain > 232 || domain != static_cast<int>(domain)) {
      m.fail("domain", "must be a whole number in [0, 232] (got " + to_text(domain) + ")");
    }
    s.domain = static_cast<int>(domain);
    if (m.has("security")) {
      note("security");
      const MapReader sec = m.map("security");
      const fs::path dir(sec.text("dir"));
      if (dir.empty()) sec.fail("dir", "must name the keystore folder (tether security init)");
      s.security_dir =
          fs::weakly_canonical(fs::absolute(dir.is_absolute() ? dir : fs::path(base_dir) / dir))
              .string();
      const double attempts = sec.number_or("discovery_attempts", s.security_discovery_attempts);
      if (!(attempts >= 1 && attempts <= 5 && attempts == static_cast<int>(attempts))) {
        sec.fail("discovery_attempts",
                 "must be a whole number in [1, 5] (got " + to_text(attempts) + ")");
      }
      s.security_discovery_attempts = static_cast<int>(attempts);
      sec.finish();
    }
    s.discovery_timeout_s = m.number_or("discovery_timeout_s", s.discovery_timeout_s);
    if (!(s.discovery_timeout_s > 0)) m.fail("discovery_timeout_s", "must be > 0");
    s.max_input_age_s = m.number_or("max_input_age_s", s.max_input_age_s);
    if (!(s.max_input_age_s > 0)) m.fail("max_input_age_s", "must be > 0");
    s.max_input_age_cap_s = m.number_or("max_input_age_cap_s", s.max_input_age_cap_s);
    if (!(s.max_input_age_cap_s >= 0 && s.max_input_age_cap_s <= 1.0)) {
      m.fail("max_input_age_cap_s",
             "must be within [0, 1] s, 0 for watches that do not follow (got " +
                 to_text(s.max_input_age_cap_s) + ")");
    }
    s.safe_on_deadline = m.boolean_or("safe_on_deadline", s.safe_on_deadline);
    for (const char* k : {"relay_rate_hz", "controller_phase"}) {
      if (graph_form && m.has(k)) {
        m.fail(k,
               "the six-section form's key: with components:, set rate_hz on the relay and "
               "phase: on the controller instance");
      }
    }
    s.relay_rate_hz = m.number_or("relay_rate_hz", s.relay_rate_hz);
    if (!(s.relay_rate_hz >= 1000 && s.relay_rate_hz <= 20000)) {
      m.fail("relay_rate_hz", "must be in [1000, 20000] (got " + to_text(s.relay_rate_hz) + ")");
    }
    const double prio = m.number_or("realtime_priority", s.realtime_priority);
    if (!(prio >= 0 && prio <= 99 && prio == static_cast<int>(prio))) {
      m.fail("realtime_priority", "must be a whole number in [0, 99] (got " + to_text(prio) + ")");
    }
    s.realtime_priority = static_cast<int>(prio);
    s.controller_phase = m.number_or("controller_phase", s.controller_phase);
    if (!(s.controller_phase >= 0 && s.controller_phase < 1)) {
      m.fail("controller_phase", "must be in [0, 1) (got " + to_text(s.controller_phase) + ")");
    }
    if (m.has("topics")) {
      const MapReader t = m.map("topics");
      for (auto& [role, name] : s.topics) name = t.text_or(role, name);
      t.finish();
      // Two roles on one topic name would be a type clash (or two streams mixed into one).
      for (std::size_t i = 0; i < s.topics.size(); ++i) {
        for (std::size_t j = i + 1; j < s.topics.size(); ++j) {
          if (s.topics[i].second != s.topics[j].second) continue;
          const std::string a = s.topics[i].first, b = s.topics[j].first;
          const std::string key = t.has(b) ? b : a;
          const bool same = std::string(kTopicRoles[i].type) == kTopicRoles[j].type;
          t.fail(key, std::string(same ? "same topic name as " : "mismatched topic types: ") +
                          "dds.topics." + (key == b ? a : b) + " is also '" + s.topics[i].second +
                          "' (" + kTopicRoles[i].type + " vs " + kTopicRoles[j].type + ")");
        }
      }
    }
    m.finish();
  }
  s.qos_file = fs::weakly_canonical(fs::absolute(qos)).string();
  return s;
}

}  // namespace tether::runtime
