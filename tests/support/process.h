// Test support: run the tether binary as a child with its stdout and stderr captured, and
// wait for what it prints with a bound (never a bare sleep).
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <dirent.h>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "text_file.h"

namespace tether::test {

inline std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

class Tether {
 public:
  explicit Tether(const std::vector<std::string>& args) {
    int out[2];
    if (pipe(out) != 0) return;
    std::vector<std::string> argv = {TETHER_BIN};
    argv.insert(argv.end(), args.begin(), args.end());
    std::vector<char*> a;
    for (auto& s : argv) a.push_back(s.data());
    a.push_back(nullptr);
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      dup2(out[1], 2);
      close(out[0]);
      execv(a[0], a.data());
      _exit(127);
    }
    close(out[1]);
    fd_ = out[0];
    fcntl(fd_, F_SETFL, O_NONBLOCK);
  }
  ~Tether() {
    if (pid_ > 0 && !done_) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
    if (fd_ >= 0) close(fd_);
  }
  // Reads output until `needle` appears or the bound passes.
  bool wait_for(const std::string& needle, double seconds) {
    const std::int64_t until = monotonic_ns() + static_cast<std::int64_t>(seconds * 1e9);
    while (output_.find(needle) == std::string::npos) {
      if (monotonic_ns() > until || !pump(50)) return output_.find(needle) != std::string::npos;
    }
    return true;
  }
  // Waits for exit (bounded); returns the exit code, or -1 on timeout or signal.
  int wait_exit(double seconds) {
    const std::int64_t until = monotonic_ns() + static_cast<std::int64_t>(seconds * 1e9);
    while (monotonic_ns() < until) {
      pump(50);
      int st = 0;
      if (waitpid(pid_, &st, WNOHANG) == pid_) {
        done_ = true;
        while (pump(0)) {
        }
        return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
      }
    }
    return -1;
  }
  pid_t pid() const { return pid_; }
  const std::string& output() const { return output_; }

 private:
  bool pump(int ms) {
    pollfd p{fd_, POLLIN, 0};
    poll(&p, 1, ms);
    char buf[4096];
    const ssize_t n = read(fd_, buf, sizeof buf);
    if (n > 0) output_.append(buf, static_cast<std::size_t>(n));
    return n != 0;  // 0: end of file
  }
  pid_t pid_ = -1;
  int fd_ = -1;
  bool done_ = false;
  std::string output_;
};

// Children of `parent` whose command line contains `needle`.
inline std::vector<pid_t> children_matching(pid_t parent, const std::string& needle) {
  std::vector<pid_t> out;
  DIR* d = opendir("/proc");
  if (!d) return out;
  while (dirent* e = readdir(d)) {
    const pid_t pid = static_cast<pid_t>(std::atoi(e->d_name));
    if (pid <= 0) continue;
    std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
    std::string s((std::istreambuf_iterator<char>(stat)), {});
    const auto rp = s.rfind(')');
    if (rp == std::string::npos) continue;
    std::istringstream rest(s.substr(rp + 2));
    std::string state;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid != parent) continue;
    std::ifstream cl("/proc/" + std::to_string(pid) + "/cmdline");
    std::string cmd((std::istreambuf_iterator<char>(cl)), {});
    for (auto& c : cmd) c = c == '\0' ? ' ' : c;
    if (cmd.find(needle) != std::string::npos) out.push_back(pid);
  }
  closedir(d);
  return out;
}

inline bool alive(pid_t pid) {
  return kill(pid, 0) == 0;
}

// An empty folder of its own for a test: <temp>/tether-<what>-<pid>-<name>, made afresh.
inline std::filesystem::path scratch_dir(const std::string& what, const std::string& name) {
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("tether-" + what + "-" + std::to_string(getpid()) + "-" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

// A column of a CSV with a header row, as numbers.
inline std::vector<double> csv_column(const std::string& path, const std::string& name) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::stringstream hs(line);
  std::string cell;
  int col = -1;
  for (int i = 0; std::getline(hs, cell, ','); ++i) {
    if (cell == name) col = i;
  }
  std::vector<double> out;
  if (col < 0) return out;
  while (std::getline(in, line)) {
    std::stringstream ss(line);
    for (int i = 0; std::getline(ss, cell, ','); ++i) {
      if (i == col) out.push_back(std::strtod(cell.c_str(), nullptr));
    }
  }
  return out;
}

// Several columns of a CSV file in one pass, by name (a name not in the header: empty).
inline std::vector<std::vector<double>> csv_columns(const std::string& path,
                                                    const std::vector<std::string>& names) {
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  std::vector<int> at(names.size(), -1);
  std::stringstream hs(line);
  for (int i = 0; std::getline(hs, cell, ','); ++i) {
    for (std::size_t n = 0; n < names.size(); ++n) {
      if (cell == names[n]) at[n] = i;
    }
  }
  std::vector<std::vector<double>> out(names.size());
  std::vector<double> row;
  while (std::getline(in, line)) {
    row.clear();
    std::size_t from = 0;
    for (;;) {
      const std::size_t comma = line.find(',', from);
      row.push_back(std::strtod(line.c_str() + from, nullptr));
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    for (std::size_t n = 0; n < names.size(); ++n) {
      if (at[n] >= 0 && static_cast<std::size_t>(at[n]) < row.size()) out[n].push_back(row[at[n]]);
    }
  }
  return out;
}

}  // namespace tether::test
