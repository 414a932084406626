// How the DDS host runs a deployment (`dds:`). Profiles are names in the XML file; nothing
// here is a QoS value.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace tether::runtime {

struct DdsSettings {
  std::string
      qos_file;  // absolute; given: against the deployment file, else config/install_paths.h
  // UDP on loopback only. SHM + UDP ("loopback") sends every best-effort sample on both,
  // which cost the paper's run 1.56 cores of the two instead of 0.99 (docs/results/dds.md),
  // and the loops then stall each other; SHM alone (0.88) discovers a restarted process
  // only after 1.8 s (no initial peer to announce to), UDP alone in 0.15 s.
  std::string participant_profile = "loopback_udp";
  // The address of the interface UDP is bound to (the XML cannot know it); empty: as the
  // profile says.
  std::string interface_address;
  std::string periodic_profile = "periodic";
  std::string delayed_profile = "delayed";  // a relay channel's output
  std::string event_profile = "event";
  // The data reader profile `tether monitor` reads the periodic topics with (deep history).
  std::string monitor_profile = "monitor";
  // Reliable, keep-all: `tether run --lockstep`, where nothing a step needs may be dropped.
  std::string lockstep_profile = "lockstep";
  int domain = 0;
  // DDS Security: the keystore folder `tether security init` wrote (absolute; given against
  // the deployment file). Empty: off. Never copied into a run folder.
  std::string security_dir;
  // With security: how many times `run`, `launch` and `deploy` start every member when
  // secured discovery did not complete (Fast DDS 2.9 now and then never authenticates a pair
  // of participants under load; fresh participants do).
  int security_discovery_attempts = 3;
  double discovery_timeout_s = 10.0;
  // Safety: an input older than this puts the affected side in safe mode.
  double max_input_age_s = 0.006;
  // A liveness watch across the link allows silence up to the link's measured round trip, but
  // never more than this (dVRK's watchdog is 30 ms); at or below max_input_age_s it is off.
  double max_input_age_cap_s = 0.03;
  // A missed deadline (about 3 periods of silence) as a safe-mode trigger of its own. Off by
  // default: on this 2-core VM a 3 ms scheduling stall of a producer is not rare, and a safe
  // episode in contact costs more tracking than the stall; the input-age bound decides.
  bool safe_on_deadline = false;
  // SCHED_FIFO priority of each component's loop thread (0: leave it to the default
  // scheduler). Without it a 2-core machine running six 1 kHz loops deschedules them for
  // milliseconds now and then. Refused (not root, no CAP_SYS_NICE): logged, the run goes on.
  int realtime_priority = 20;
  // The six-section form's relay rate and controller phase (components: sets them on the
  // instances, as `rate_hz:` and `phase:`).
  double relay_rate_hz = 2000.0;
  double controller_phase = 0.5;
  // The components' health topic (and, in the six-section form, every topic by its role).
  std::vector<std::pair<std::string, std::string>> topics;
  // Where each key came from, for errors found later (profiles missing from the XML file).
  std::string source_file;
  std::vector<std::pair<std::string, int>> lines;  // dotted key -> 1-based line
  int line_of(const std::string& key) const {
    for (const auto& l : lines) {
      if (l.first == key) return l.second;
    }
    return 0;
  }
  const std::string& topic(const std::string& role) const {
    for (const auto& t : topics) {
      if (t.first == role) return t.second;
    }
    static const std::string none;
    return none;
  }
};

}  // namespace tether::runtime
