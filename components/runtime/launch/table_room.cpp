#include "runtime/launch/table_room.h"

#include <sys/statvfs.h>

#include <cmath>
#include <cstdio>

#include "runtime/graph/graph.h"

namespace tether::launch {

double table_bytes(const runtime::Deployment& d, const std::vector<std::string>& instances) {
  const runtime::Graph g(d);
  const double ticks = std::llround(d.duration_s / d.period_s) + 1.0;
  double bytes = 0.0;
  for (const std::string& name : instances) {
    const std::size_t n = g.index(name);
    if (n == runtime::GraphEdge::kNone) continue;
    const runtime::GraphNode& node = g.nodes()[n];
    // k, t, the signals, then (a component) its safe flag and an age per input; and the
    // table's hidden row mark (dds/component_host.cpp, dds/relay_host.cpp).
    double columns = 2.0 + static_cast<double>(node.setup->signals().size()) + 1.0;
    if (!node.channels) columns += 1.0 + static_cast<double>(node.setup->inputs().size());
    bytes += ticks * columns * 8.0;
  }
  return bytes;
}

std::string check_table_room(const runtime::Deployment& d,
                             const std::vector<std::string>& instances, const std::string& root) {
  struct statvfs fs {};
  if (statvfs(root.c_str(), &fs) != 0) return "";  // no spool there: tables stay in memory
  const double free_bytes = static_cast<double>(fs.f_bavail) * static_cast<double>(fs.f_frsize);
  const double need = table_bytes(d, instances);
  if (need <= free_bytes) return "";
  char msg[256];
  std::snprintf(msg, sizeof msg,
                "duration_s: the components record every tick, and their tables would take "
                "%.1f GB for %.0f s; %s has %.1f GB free",
                need / 1e9, d.duration_s, root.c_str(), free_bytes / 1e9);
  return msg;
}

}  // namespace tether::launch
