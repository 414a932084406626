#include "runtime/config/yaml_reader.h"

#include <cmath>
#include <map>
#include <set>
#include <sstream>

#include "framework/registry.h"

namespace tether::runtime {

void Source::fail(const YAML::Node& node, const std::string& key,
                  const std::string& message) const {
  for (const std::string& o : overridden) {
    if (key == o || key.rfind(o + ".", 0) == 0 || key.rfind(o + "[", 0) == 0) {
      throw DeploymentError(file + ": --set " + o + ": " + key + ": " + message);
    }
  }
  std::ostringstream os;
  os << file;
  if (node.IsDefined() && node.Mark().line >= 0) os << ":" << node.Mark().line + 1;
  os << ": " << key << ": " << message;
  throw DeploymentError(os.str());
}

MapReader::MapReader(const Source& src, const YAML::Node& node, std::string path)
    : src_(src), node_(node), path_(std::move(path)) {
  if (!node_.IsMap()) src_.fail(node_, path_.empty() ? "(top level)" : path_, "must be a mapping");
}

std::string MapReader::key_path(const std::string& key) const {
  if (key.empty()) return path_;  // the mapping itself
  return path_.empty() ? key : path_ + "." + key;
}

bool MapReader::has(const std::string& key) const {
  return node_[key].IsDefined();
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  const YAML::Node n = !key.empty() && has(key) ? node_[key] : node_;
  src_.fail(n, key_path(key), message);
}

YAML::Node MapReader::node(const std::string& key) const {
  used_.insert(key);
  const YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) missing(key);
  return n;
}

namespace {

int line_of(const YAML::Node& n) {
  return n.IsDefined() && n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
}

// Close enough to be a typo of `known`: one edit in a short key, a third of a long one.
bool near_miss(const std::string& given, const std::string& known) {
  const std::size_t limit = std::max<std::size_t>(1, std::max(given.size(), known.size()) / 3);
  return given != known && fw::edit_distance(given, known) <= limit;
}

std::string key_text(const YAML::Node& key) {
  return key.IsScalar() ? key.Scalar() : std::string("(a key that is not a scalar)");
}

// A typo of `key` rather than another key of the same mapping: one letter too many or too
// few, or two neighbours swapped. Keys further apart (tau1 and tau2, theta_min, theta_max
// and theta_init) are often all valid, and the other one may not have been read yet.
bool typo_of(const std::string& given, const std::string& key) {
  const std::size_t n = given.size(), m = key.size();
  if (n + 1 == m || m + 1 == n) return fw::edit_distance(given, key) == 1;
  if (n != m) return false;
  std::size_t i = 0;
  while (i < n && given[i] == key[i]) ++i;
  return i + 1 < n && given[i] == key[i + 1] && given[i + 1] == key[i] &&
         given.compare(i + 2, std::string::npos, key, i + 2, std::string::npos) == 0;
}

}  // namespace

void MapReader::missing(const std::string& key, const std::string& why) const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = key_text(it->first);
    if (!used_.count(k) && typo_of(k, key)) {
      src_.fail(it->first, key_path(k), "unknown key (did you mean " + key + "?)");
    }
  }
  fail(key, "is required" + (why.empty() ? "" : " (" + why + ")"));
}

namespace {

// The walk of check_unique_keys: each node once. An alias is the node it names (the same
// mark), so a document of nested aliases ("a billion laughs") costs its size, not its
// expansion; and a document is refused past a million nodes, before anything reads it.
struct KeyWalk {
  static constexpr std::size_t kMaxNodes = 1'000'000;
  std::set<int> seen;  // the marks of nodes with children already walked
  std::size_t nodes = 0;
};

void check_unique_keys(const Source& src, const YAML::Node& node, const std::string& path,
                       KeyWalk& walk) {
  if (++walk.nodes > KeyWalk::kMaxNodes) {
    src.fail(node, path.empty() ? "(document)" : path,
             "more than " + std::to_string(KeyWalk::kMaxNodes) + " nodes: not a deployment");
  }
  if (!node.IsSequence() && !node.IsMap()) return;
  const int at = node.Mark().pos;
  if (at >= 0 && !walk.seen.insert(at).second) return;  // an alias of a node already walked
  const auto child = [&path](const std::string& k) { return path.empty() ? k : path + "." + k; };
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      check_unique_keys(src, node[i], path + "[" + std::to_string(i) + "]", walk);
    }
    return;
  }
  std::map<std::string, int> first_line;
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string k = key_text(it->first);
    const auto [line, fresh] = first_line.emplace(k, line_of(it->first));
    if (!fresh) {
      src.fail(it->first, child(k),
               "duplicate key (also at line " + std::to_string(line->second) + ")");
    }
    check_unique_keys(src, it->second, child(k), walk);
  }
}

}  // namespace

void check_unique_keys(const Source& src, const YAML::Node& node, const std::string& path) {
  KeyWalk walk;
  check_unique_keys(src, node, path, walk);
}

double as_number(const Source& src, const YAML::Node& n, const std::string& key) {
  if (!n.IsScalar()) src.fail(n, key, "must be a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    src.fail(n, key, "must be a number (got '" + n.Scalar() + "')");
  }
  if (!std::isfinite(v)) src.fail(n, key, "must be finite (got '" + n.Scalar() + "')");
  return v;
}

double MapReader::number(const std::string& key) const {
  return as_number(src_, node(key), key_path(key));
}

double MapReader::number_or(const std::string& key, double fallback) const {
  used_.insert(key);
  return has(key) ? number(key) : fallback;
}

std::string MapReader::text(const std::string& key) const {
  const YAML::Node n = node(key);
  if (!n.IsScalar()) src_.fail(n, key_path(key), "must be a string");
  return n.Scalar();
}

std::string MapReader::text_or(const std::string& key, const std::string& fallback) const {
  used_.insert(key);
  return has(key) ? text(key) : fallback;
}

bool MapReader::boolean_or(const std::string& key, bool fallback) const {
  used_.insert(key);
  if (!has(key)) return fallback;
  const YAML::Node n = node(key);
  try {
    return n.as<bool>();
  } catch (const YAML::Exception&) {
    src_.fail(n, key_path(key), "must be true or false (got '" + n.Scalar() + "')");
  }
}

std::vector<double> MapReader::numbers(const std::string& key, std::size_t expected) const {
  const YAML::Node n = node(key);
  if (!n.IsSequence() || n.size() != expected) {
    src_.fail(n, key_path(key), "must be a list of " + std::to_string(expected) + " numbers");
  }
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(as_number(src_, n[i], key_path(key) + "[" + std::to_string(i) + "]"));
  }
  return out;
}

MapReader MapReader::map(const std::string& key) const {
  return MapReader(src_, node(key), key_path(key));
}

std::string MapReader::choice(const std::string& key, const std::vector<std::string>& choices,
                              const std::string& fallback) const {
  std::string v = text_or(key, fallback);
  for (const std::string& c : choices) {
    if (v == c) return v;
  }
  std::string list;
  for (const std::string& c : choices) list += (list.empty() ? "" : ", ") + c;
  fail(key, "must be one of " + list + " (got '" + v + "')");
}

void MapReader::finish() const {
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string k = key_text(it->first);
    if (used_.count(k)) continue;
    std::string best;
    std::size_t best_d = 0;
    for (const std::string& known : used_) {
      const std::size_t d = fw::edit_distance(k, known);
      if (near_miss(k, known) && (best.empty() || d < best_d)) {
        best = known;
        best_d = d;
      }
    }
    src_.fail(it->first, key_path(k),
              best.empty() ? "unknown key" : "unknown key (did you mean " + best + "?)");
  }
}

}  // namespace tether::runtime
