// The columns of an instance's table (dds/table.h), for both hosts; and before a run starts,
// the check that the tables its components will fill (every tick of every instance, 8 bytes
// a column, in tmpfs so that they survive a kill -9) fit in the spool's file system, or the
// run is refused before anything starts. Without it a long run
// (a day at 1 kHz is 86 million ticks, 30 GB for the controller alone) would start, fail to
// back its tables and fall back to allocating them on the heap.
#pragma once

#include <string>
#include <vector>

#include "runtime/config/deployment.h"
#include "runtime/graph/graph.h"

namespace tether::dds {

// k, t and the signals; then, for a component (not a relay), its safe flag and the age of
// each input.
std::vector<std::string> table_columns(const runtime::GraphNode& node);

// The bytes the tables of `instances` take over the whole run.
double table_bytes(const runtime::Deployment& d, const std::vector<std::string>& instances);

// "" when they fit in the free space of `root`; else the error, naming duration_s.
std::string check_table_room(const runtime::Deployment& d,
                             const std::vector<std::string>& instances, const std::string& root);

}  // namespace tether::dds
