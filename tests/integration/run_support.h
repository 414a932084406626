// What the multi-process tests of `tether run` share: the paper's deployment file, a fresh
// folder per test, and the shared-memory files a run leaves (a killed process cannot clean up).
#pragma once

#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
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

// The calling thread under SCHED_FIFO one above `priority` (the components'), from here to
// release() or the end of the scope, so that what it does then is not preempted by them. If
// it may not (not root, no CAP_SYS_NICE) it stays as it was.
class FifoAbove {
 public:
  explicit FifoAbove(int priority) {
    pthread_getschedparam(pthread_self(), &policy_, &param_);
    const sched_param p{priority + 1};
    raised_ = pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
  }
  FifoAbove(const FifoAbove&) = delete;
  FifoAbove& operator=(const FifoAbove&) = delete;
  ~FifoAbove() { release(); }
  void release() {
    if (raised_) pthread_setschedparam(pthread_self(), policy_, &param_);
    raised_ = false;
  }

 private:
  int policy_ = SCHED_OTHER;
  sched_param param_{};
  bool raised_ = false;
};

}  // namespace tether::test
