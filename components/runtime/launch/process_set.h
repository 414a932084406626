// The children of a launcher, polled together: their protocol lines, a bounded stop, and
// the lines of a file descriptor the launcher itself reads (its own stdin under `deploy`).
#pragma once

#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "runtime/launch/child_process.h"

namespace tether::launch {

using Children = std::vector<std::unique_ptr<ChildProcess>>;

std::int64_t monotonic_now_ns();

// Complete lines from a non-blocking file descriptor; eof() once the writer has gone.
class LineInput {
 public:
  explicit LineInput(int fd);
  int fd() const { return fd_; }
  void read_lines(std::vector<std::string>& lines);
  bool eof() const { return eof_; }

 private:
  int fd_;
  std::string partial_;
  bool eof_ = false;
};

// Polls the children's stdout (and `extra`, if given) for up to `ms`; returns the lines each
// child printed. Lines of `extra` are appended to `extra_lines`.
std::vector<std::pair<ChildProcess*, std::string>> poll_lines(
    Children& cs, int ms, LineInput* extra = nullptr,
    std::vector<std::string>* extra_lines = nullptr);

// SIGTERM, then SIGKILL after `grace_s`; reaps everything. No process is left behind.
void stop_all(Children& cs, double grace_s);

// Follows log files as they grow and copies their complete lines to a stream, each behind
// a prefix (the host's name under `deploy`, nothing under `launch`).
class LogTail {
 public:
  void follow(const std::string& path, std::string prefix);
  void pump(std::FILE* to);  // copies what is new
 private:
  struct File {
    std::string path, prefix, partial;
    long offset = 0;
  };
  std::vector<File> files_;
};

}  // namespace tether::launch
