// Test support: values read from a run's summary.json (flat scans are enough: the summary's
// keys are unique within each object).
#pragma once

#include <cmath>
#include <cstdlib>
#include <string>

namespace tether::test {

// The number after "key": in the first object that follows `within` (or the whole text).
inline double json_number(const std::string& text, const std::string& key,
                          const std::string& within = "") {
  std::size_t from = 0;
  if (!within.empty()) {
    from = text.find("\"" + within + "\": {");
    if (from == std::string::npos) return std::nan("");
  }
  const auto at = text.find("\"" + key + "\": ", from);
  if (at == std::string::npos) return std::nan("");
  return std::strtod(text.c_str() + at + key.size() + 4, nullptr);
}

// The string after "key": in the first object that follows `within`; "" when absent.
inline std::string json_string(const std::string& text, const std::string& key,
                               const std::string& within = "") {
  std::size_t from = 0;
  if (!within.empty()) {
    from = text.find("\"" + within + "\": {");
    if (from == std::string::npos) return "";
  }
  const auto at = text.find("\"" + key + "\": \"", from);
  if (at == std::string::npos) return "";
  const auto start = at + key.size() + 5;
  return text.substr(start, text.find('"', start) - start);
}

}  // namespace tether::test
