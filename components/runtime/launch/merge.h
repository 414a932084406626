// After a distributed run: the components' own tables joined by tick into the same
// recording.csv and metrics a lockstep run writes.
#pragma once

#include <string>

#include "runtime/deployment.h"
#include "runtime/lockstep_executor.h"

namespace tether::launch {

// Reads <dir>/{master,slave,controller,operator,relay}.csv, writes <dir>/recording.csv and
// returns the metrics over the ticks every component recorded. Throws std::runtime_error.
runtime::SimResult merge_run(const runtime::Deployment& d, const std::string& dir);

}  // namespace tether::launch
