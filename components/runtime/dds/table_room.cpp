#include "runtime/dds/table_room.h"

#include <sys/statvfs.h>

#include <cmath>
#include <cstdio>

namespace tether::dds {

std::vector<std::string> table_columns(const runtime::GraphNode& node) {
  std::vector<std::string> cols = {"k", "t"};
  for (const auto& sig : node.setup->signals()) cols.push_back(sig.name);
  if (node.channels) return cols;  // a relay records its channels' delays and faults only
  cols.push_back("safe");
  for (const auto& in : node.setup->inputs()) cols.push_back("age_" + in->name() + "_ms");
  return cols;
}

double table_bytes(const runtime::Deployment& d, const std::vector<std::string>& instances) {
  const runtime::Graph g(d);
  const double ticks = std::llround(d.duration_s / d.period_s) + 1.0;
  double bytes = 0.0;
  for (const std::string& name : instances) {
    const std::size_t n = g.index(name);
    if (n == runtime::GraphEdge::kNone) continue;
    // Its columns and the table's hidden row mark.
    bytes += ticks * static_cast<double>(table_columns(g.nodes()[n]).size() + 1) * 8.0;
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

}  // namespace tether::dds
