#include "runtime/launch/host_keys.h"

#include <unistd.h>

#include <cstdlib>

#include "runtime/launch/component_names.h"
#include "runtime/launch/gather.h"

namespace tether::launch {

std::string push_keys(const runtime::Deployment& d, const HostPart& p) {
  if (d.dds.security_dir.empty()) return "";
  const std::string& name = p.host->name;
  std::vector<std::string> pack = {"tar",
                                   "-C",
                                   d.dds.security_dir,
                                   "-cf",
                                   "-",
                                   "identity_ca.cert.pem",
                                   "permissions_ca.cert.pem",
                                   "governance.p7s"};
  for (const std::string& c : component_names(d, p.host)) pack.push_back("participants/" + c);
  std::string tar = "/tmp/tether-keys-XXXXXX";  // mkstemp: created 0600
  const int fd = mkstemp(tar.data());
  if (fd < 0) return "host " + name + ": could not create a temporary file for its keys";
  close(fd);
  std::string failure;
  if (run_to_file(pack, tar, p.log_path, 30.0) != 0) {
    failure = "host " + name + ": could not pack its keys from " + d.dds.security_dir;
  } else {
    std::vector<std::string> unpack = p.host->runner;
    for (const char* a : {"sh", "-c"}) unpack.emplace_back(a);
    unpack.push_back("umask 077 && mkdir -p '" + remote_keys(p) + "' && tar -xpf - -C '" +
                     remote_keys(p) + "'");
    if (run_with_input(unpack, tar, p.log_path, 30.0) != 0) {
      failure = "host " + name + ": could not copy its keys to " + remote_keys(p) + " through '" +
                p.host->runner_text + "'";
    }
  }
  unlink(tar.c_str());
  return failure;
}

}  // namespace tether::launch
