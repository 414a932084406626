// What the multi-process tests of `tether run` share: the paper's deployment file, a fresh
// folder per test, and the shared-memory files a run leaves (a killed process cannot clean up).
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <set>
#include <string>

#include "support/paper.h"
#include "support/summary.h"

namespace tether::test {

inline std::string paper_yaml() {
  return test::source_path("deployment/paper.yaml");
}

inline std::filesystem::path temp_dir(const std::string& name) {
  std::filesystem::path p = std::filesystem::path(::testing::TempDir()) /
                            ("tether-it-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

inline std::set<std::string> shm_files() {
  std::set<std::string> s;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator("/dev/shm", ec))
    s.insert(e.path().filename().string());
  return s;
}

}  // namespace tether::test
