// DDS Security keys under `deploy`: each host gets, in its remote folder, only what its own
// components need of the deployment's keystore (the two CA certificates, the governance and
// the participants/<name>/ folders of the components placed on it; never ca/), before its
// launch starts, and loses them with that folder at the end of the run, whatever its outcome.
#pragma once

#include <string>

#include "runtime/config/deployment.h"
#include "runtime/launch/host_members.h"

namespace tether::launch {

// Where the host's launch finds its keys: <remote_dir>/keys.
inline std::string remote_keys(const HostPart& p) {
  return p.remote_dir + "/keys";
}

// Copies the host's keys there through its runner: a tar of them (written to a 0600 file
// under /tmp here, removed at once) unpacked with umask 077 and the files' own modes, so
// the folders are 0700 and the keys 0600 whatever the remote umask. Returns the failure, or
// "" (also when `dds.security` is off: nothing to copy).
std::string push_keys(const runtime::Deployment& d, const HostPart& p);

}  // namespace tether::launch
