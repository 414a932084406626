// The end of `deploy` on each host, through the host's runner: its part of the run folder
// copied back (`tar`) and everything the run wrote there removed.
#pragma once

#include <string>
#include <vector>

#include "runtime/config/deployment.h"
#include "runtime/launch/host_members.h"
#include "runtime/record/run_folder.h"

namespace tether::launch {

// Runs argv with its stdout into `out_path` (stderr appended to `err_path`), waiting at most
// `timeout_s`; returns its exit status, or -1 when it had to be killed or did not run.
int run_to_file(const std::vector<std::string>& argv, const std::string& out_path,
                const std::string& err_path, double timeout_s);

// The same with its stdin from `in_path` and its stdout discarded.
int run_with_input(const std::vector<std::string>& argv, const std::string& in_path,
                   const std::string& err_path, double timeout_s);

// Copies the host's part into <folder>/hosts/NAME and moves its components' tables and
// stats to the top, where merge and the summary read them. Returns the failure, or "".
std::string fetch_part(const runtime::Deployment& d, const HostPart& p,
                       const runtime::RunFolder& folder);

// Removes the host's remote folder, part and all. Returns the failure, or "".
std::string remove_part(const HostPart& p);

}  // namespace tether::launch
