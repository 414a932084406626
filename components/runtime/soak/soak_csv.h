// Column reading of the run folder's CSV tables and the soak's own files: only the columns
// asked for, by name, parsed with strtod (an hour at 1 kHz is 3.6 million rows).
#pragma once

#include <map>
#include <string>
#include <vector>

namespace tether::soak {

struct Columns {
  std::vector<std::string> names;
  std::vector<std::vector<double>> values;     // values[i] is column names[i]
  std::vector<std::vector<std::string>> text;  // the same for text columns
  std::size_t rows = 0;
  const std::vector<double>& operator[](const std::string& name) const;
  const std::vector<std::string>& str(const std::string& name) const;
};

// Reads the named numeric and text columns. Throws std::runtime_error naming the file when
// it is missing (and required) or lacks a column.
Columns read_columns(const std::string& path, const std::vector<std::string>& numeric,
                     const std::vector<std::string>& textual = {}, bool required = true);

// The numeric members of a flat JSON object (one level; nested objects by "outer.inner").
std::map<std::string, double> json_numbers(const std::string& text);
// The string members ("exit": "signal 9 (Killed)"), nested as above.
std::map<std::string, std::string> json_strings(const std::string& text);
std::string read_text(const std::string& path);

}  // namespace tether::soak
