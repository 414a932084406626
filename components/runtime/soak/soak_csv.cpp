#include "runtime/soak/soak_csv.h"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace tether::soak {

const std::vector<double>& Columns::operator[](const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return values[i];
  }
  throw std::runtime_error("no column " + name);
}

const std::vector<std::string>& Columns::str(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return text[i];
  }
  throw std::runtime_error("no column " + name);
}

Columns read_columns(const std::string& path, const std::vector<std::string>& numeric,
                     const std::vector<std::string>& textual, bool required) {
  Columns c;
  std::ifstream in(path);
  if (!in) {
    if (required) throw std::runtime_error(path + ": missing");
    c.names = numeric;
    c.values.resize(numeric.size());
    c.names.insert(c.names.end(), textual.begin(), textual.end());
    c.text.resize(c.names.size());
    c.values.resize(c.names.size());
    return c;
  }
  std::string line;
  std::getline(in, line);
  std::vector<std::string> header;
  {
    std::stringstream hs(line);
    std::string cell;
    while (std::getline(hs, cell, ',')) header.push_back(cell);
  }
  c.names = numeric;
  c.names.insert(c.names.end(), textual.begin(), textual.end());
  std::vector<int> where(header.size(), -1);
  for (std::size_t i = 0; i < c.names.size(); ++i) {
    bool found = false;
    for (std::size_t h = 0; h < header.size(); ++h) {
      if (header[h] == c.names[i]) {
        where[h] = static_cast<int>(i);
        found = true;
      }
    }
    if (!found) throw std::runtime_error(path + ": no column '" + c.names[i] + "'");
  }
  c.values.resize(c.names.size());
  c.text.resize(c.names.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const char* p = line.c_str();
    for (std::size_t h = 0; h < header.size(); ++h) {
      const char* comma = std::strchr(p, ',');
      const char* end = comma ? comma : p + std::strlen(p);
      if (where[h] >= 0) {
        const auto i = static_cast<std::size_t>(where[h]);
        if (i < numeric.size()) {
          c.values[i].push_back(std::strtod(p, nullptr));
        } else {
          c.text[i].emplace_back(p, end);
        }
      }
      if (!comma) break;
      p = comma + 1;
    }
    ++c.rows;
    // A short (truncated) last line: pad so every column has one value per row.
    for (std::size_t i = 0; i < c.names.size(); ++i) {
      if (i < numeric.size() && c.values[i].size() < c.rows) c.values[i].push_back(std::nan(""));
      if (i >= numeric.size() && c.text[i].size() < c.rows) c.text[i].emplace_back();
    }
  }
  return c;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

namespace {
// A minimal reader for the flat JSON the runtime writes: members, nested objects, lists
// skipped. Good for our own files only (no escapes in keys).
template <class F>
void walk(const std::string& s, F&& on_value) {
  std::vector<std::string> path;
  std::string key;
  bool expect_key = false;
  int list = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char ch = s[i];
    if (ch == '"') {  // strings first: they may hold any of the structural characters
      const std::size_t close = s.find('"', i + 1);
      const std::string str = s.substr(i + 1, close - i - 1);
      i = close;
      if (list > 0) continue;
      if (expect_key) {
        key = str;
        expect_key = false;
      } else {
        on_value(path, key, str, true);
      }
      continue;
    }
    if (ch == '[' || ch == ']') {
      list += ch == '[' ? 1 : -1;
      continue;
    }
    if (list > 0 || ch == ':' || std::isspace(static_cast<unsigned char>(ch))) continue;
    if (ch == '{') {
      if (!key.empty()) path.push_back(key);
      key.clear();
      expect_key = true;
    } else if (ch == '}') {
      if (!path.empty()) path.pop_back();
      key.clear();
    } else if (ch == ',') {
      expect_key = true;
    } else if (!expect_key) {
      const std::size_t end = s.find_first_of(",}\n", i);
      on_value(path, key, s.substr(i, end - i), false);
      i = end - 1;
    }
  }
}
std::string join(const std::vector<std::string>& path, const std::string& key) {
  std::string out;
  for (const auto& p : path) out += p + ".";
  return out + key;
}
}  // namespace

std::map<std::string, double> json_numbers(const std::string& text) {
  std::map<std::string, double> out;
  walk(text, [&out](const std::vector<std::string>& path, const std::string& key,
                    const std::string& v, bool is_string) {
    if (is_string) return;
    if (v == "true" || v == "false") {
      out[join(path, key)] = v == "true" ? 1.0 : 0.0;
    } else if (v != "null") {
      out[join(path, key)] = std::strtod(v.c_str(), nullptr);
    }
  });
  return out;
}

std::map<std::string, std::string> json_strings(const std::string& text) {
  std::map<std::string, std::string> out;
  walk(text, [&out](const std::vector<std::string>& path, const std::string& key,
                    const std::string& v, bool is_string) {
    if (is_string) out[join(path, key)] = v;
  });
  return out;
}

}  // namespace tether::soak
