// The `hosts:` and `discovery:` sections of a deployment and the `host:` key of each
// component section.
#pragma once

#include <string>
#include <vector>

#include "runtime/topology.h"
#include "runtime/yaml_reader.h"

namespace tether::runtime {

// The components a deployment places, in start order.
extern const char* const kComponentNames[6];

// Reads hosts, discovery and every component's `host:`; removes the `host:` keys from
// `root` so the component sections are read as before. Errors name file:line and key.
Topology parse_topology(const MapReader& top, YAML::Node root);

// Splits a runner command into words: whitespace separates, '...' and "..." quote.
std::vector<std::string> split_words(const std::string& s);

}  // namespace tether::runtime
