// Test support: a whole file as text (empty when it cannot be read). Apart from process.h so
// that tests which start no process can use it.
#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace tether::test {

inline std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace tether::test
