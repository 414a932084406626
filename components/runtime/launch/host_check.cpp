#include "runtime/launch/host_check.h"

#include <arpa/inet.h>
#include <ifaddrs.h>
#include <net/if.h>
#include <netinet/in.h>

#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

namespace tether::launch {
namespace {

std::uint64_t counter(const std::string& interface, const char* name) {
  std::ifstream in("/sys/class/net/" + interface + "/statistics/" + name);
  std::uint64_t v = 0;
  in >> v;
  return v;
}

}  // namespace

std::string check_host_interface(const runtime::Deployment& d, const runtime::Host& h) {
  const std::string at =
      d.source_path + ":" + std::to_string(h.interface_line) + ": hosts." + h.name + ".interface: ";
  ifaddrs* list = nullptr;
  if (getifaddrs(&list) != 0) return at + "cannot list this machine's interfaces";
  std::set<std::string> names;
  bool exists = false, has_address = false;
  std::string addresses;
  for (ifaddrs* i = list; i; i = i->ifa_next) {
    names.insert(i->ifa_name);
    if (h.interface != i->ifa_name) continue;
    exists = true;
    if (!i->ifa_addr || i->ifa_addr->sa_family != AF_INET) continue;
    char buf[INET_ADDRSTRLEN] = {};
    inet_ntop(AF_INET, &reinterpret_cast<sockaddr_in*>(i->ifa_addr)->sin_addr, buf, sizeof buf);
    addresses += (addresses.empty() ? "" : ", ") + std::string(buf);
    if (h.address == buf) has_address = true;
  }
  freeifaddrs(list);
  if (!exists) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    return at + "'" + h.interface + "' does not exist on host '" + h.name +
           "' (its interfaces: " + all + ")";
  }
  if (!has_address) {
    return d.source_path + ":" + std::to_string(h.line) + ": hosts." + h.name + ".address: '" +
           h.address + "' is not an address of " + h.interface + " on host '" + h.name + "' (" +
           (addresses.empty() ? "it has none" : "it has " + addresses) + ")";
  }
  return "";
}

bool udp_port_bound(int port) {
  std::ifstream in("/proc/net/udp");
  std::string line;
  char want[8];
  std::snprintf(want, sizeof want, ":%04X", static_cast<unsigned>(port));
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    std::istringstream f(line);
    std::string slot, local;
    f >> slot >> local;
    if (local.size() >= 5 && local.compare(local.size() - 5, 5, want) == 0) return true;
  }
  return false;
}

InterfaceCounters read_counters(const std::string& interface) {
  return {counter(interface, "rx_bytes"), counter(interface, "tx_bytes"),
          counter(interface, "rx_packets"), counter(interface, "tx_packets")};
}

}  // namespace tether::launch
