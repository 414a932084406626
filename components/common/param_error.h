// Configuration-time validation. A parameter struct's validate() throws ParamError naming
// the dotted key (relative to the component) and the bad value; the deployment loader
// prefixes the file, line and full key path. Never used on the real-time path.
#pragma once

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace tether {

class ParamError : public std::invalid_argument {
 public:
  ParamError(std::string key, const std::string& message)
      : std::invalid_argument(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

template <class T>
std::string to_text(const T& v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// Throws ParamError(key, "<what> (got <value>)") unless ok.
template <class T>
void require(bool ok, const std::string& key, const T& value, const std::string& what) {
  if (!ok) throw ParamError(key, what + " (got " + to_text(value) + ")");
}

inline void require_positive(double v, const std::string& key) {
  require(v > 0.0, key, v, "must be > 0");
}
inline void require_non_negative(double v, const std::string& key) {
  require(v >= 0.0, key, v, "must be >= 0");
}

// A per-axis parameter: one value (every axis) or one per axis of the deployment's `axes`.
inline void require_per_axis(const std::vector<double>& v, std::size_t axes,
                             const std::string& key) {
  if (v.size() == 1 || v.size() == axes) return;
  throw ParamError(key, "has " + std::to_string(v.size()) +
                            " values: give one (every axis) or one per axis (axes: " +
                            std::to_string(axes) + ")");
}

}  // namespace tether
