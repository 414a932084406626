#include "runtime/launch/line_input.h"

#include <fcntl.h>
#include <unistd.h>

namespace tether::launch {

LineInput::LineInput(int fd) {
  reset(fd);
}

void LineInput::reset(int fd) {
  fd_ = fd;
  partial_.clear();
  eof_ = false;
  if (fd_ >= 0) fcntl(fd_, F_SETFL, fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

void LineInput::read_lines(std::vector<std::string>& lines) {
  if (fd_ < 0) return;
  char buf[4096];
  for (;;) {
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n == 0) eof_ = true;
    if (n <= 0) break;
    partial_.append(buf, static_cast<std::size_t>(n));
  }
  std::size_t at;
  while ((at = partial_.find('\n')) != std::string::npos) {
    lines.push_back(partial_.substr(0, at));
    partial_.erase(0, at + 1);
  }
}

}  // namespace tether::launch
