// Reads a component's parameters from its YAML section through the struct's visit(): every
// key it visits is read and checked where it stands (file:line: key: message), keys nobody
// visits are errors, and the struct's validate() runs last with its errors placed at the
// offending key's line.
#pragma once

#include <functional>

#include <filesystem>
#include <map>
#include <set>
#include <string>

#include "framework/params.h"
#include "runtime/config/yaml_reader.h"

namespace tether::runtime {

struct ReadContext {
  std::filesystem::path base;  // relative trace files are read from here
  double horizon_s = 0.0;      // the run's duration: delay profiles are checked over it
  double period_s = 1e-3;
  // Delays a connection may name instead of giving a spec (`delay: tau1`): the six-section
  // form's split, for a controller given as a graph. Null elsewhere.
  const std::map<std::string, fw::DelaySpec>* named_delays = nullptr;
};

// Reads `section` into `params`; returns the dotted keys the section gave (relative to it).
std::set<std::string> read_params(const MapReader& section, fw::ParamsBase& params,
                                  const ReadContext& ctx);

// Runs validate() and reports a ParamError at its key's node within `section`.
void validate_params(const MapReader& section, const fw::ParamsBase& params);
// Runs a check that throws ParamError, failing at the section's key it names.
void validate_with(const MapReader& section, const std::function<void()>& check);

}  // namespace tether::runtime
