// Reads relay faults from YAML: the `relay.faults` list of a deployment and the relay faults
// of a soak spec share this parser, so both reject the same mistakes with file:line errors.
#pragma once

#include <vector>

#include "relay/relay_faults.h"
#include "runtime/yaml_reader.h"

namespace tether::runtime {

// One fault mapping: {at, kind, duration, channels, and the kind's own keys}. finish() is
// left to the caller, which may read keys of its own (a soak spec's recover_within_s).
RelayFault parse_relay_fault(const MapReader& m);

// The list under `key` of `parent` (absent: none). Each fault must end by `duration_s`.
std::vector<RelayFault> parse_relay_faults(const MapReader& parent, const std::string& key,
                                           double duration_s);

// Checks that a fault ends within the run, naming its `at` key otherwise.
void check_fault_in_run(const MapReader& m, double at_s, double end_s, double run_s);

}  // namespace tether::runtime
