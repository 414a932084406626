// Complete lines read from a non-blocking file descriptor: a child's stdout, or the
// launcher's own stdin under `deploy`.
#pragma once

#include <string>
#include <vector>

namespace tether::launch {

// Complete lines from a non-blocking file descriptor; eof() once the writer has gone.
class LineInput {
 public:
  explicit LineInput(int fd = -1);  // fd < 0: nothing to read
  void reset(int fd);               // a new descriptor (a restarted child), partial line dropped
  int fd() const { return fd_; }
  void read_lines(std::vector<std::string>& lines);
  bool eof() const { return eof_; }

 private:
  int fd_;
  std::string partial_;
  bool eof_ = false;
};

}  // namespace tether::launch
