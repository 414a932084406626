// The `dds:` section of a deployment: profile names, domain, safety bounds, topic names.
#pragma once

#include "runtime/deployment.h"
#include "runtime/yaml_reader.h"

namespace tether::runtime {

// The roles a topic plays and the IDL type each carries.
struct TopicRole {
  const char* role;
  const char* type;
  const char* default_name;
};
extern const TopicRole kTopicRoles[];
extern const std::size_t kTopicRoleCount;

// Reads `dds:` (optional as a whole; every key has a default). `base` resolves qos_file.
// With hosts declared the participant profile defaults to `lan` and the interface address
// comes from each host, not from dds.interface_address.
DdsSettings parse_dds(const MapReader& top, const std::string& base_dir, bool hosts_declared);

}  // namespace tether::runtime
