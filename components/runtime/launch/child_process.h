// A component process started by the launcher: fork/exec with its stdin and stdout on
// pipes (the line protocol of dds/participant_app.h) and its stderr in a log file.
#pragma once

#include <sys/resource.h>
#include <sys/types.h>

#include <string>
#include <vector>

#include "runtime/launch/line_input.h"

namespace tether::launch {

class ChildProcess {
 public:
  ChildProcess(std::string name, std::vector<std::string> argv, std::string log_path);
  ~ChildProcess();  // never leaves a process behind: SIGKILL if still running
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;

  // In a process group of its own: signals reach everything it started (a runner's
  // children), and a Ctrl-C at the terminal reaches only the launcher, which stops it.
  void set_own_group() { own_group_ = true; }
  void start();  // throws std::runtime_error; argv[0] looked up in PATH
  // After it exited: the next start() is a first one again (an attempt at the start that
  // failed before anything ran; neither a restart nor its CPU counts).
  void forget_exit() {
    if (!exited_) return;
    pid_ = -1;
    exited_ = false;
    status_ = 0;
    usage_ = {};
  }
  bool send(const std::string& line);  // one line on its stdin
  void close_stdin();                  // EOF on its stdin
  // Reads what is available on its stdout; complete lines are appended to `lines`.
  void read_lines(std::vector<std::string>& lines);
  int stdout_fd() const { return out_.fd(); }
  void signal(int sig) const;
  // Non-blocking reap. True once it has exited (status and rusage are then valid).
  bool reap();
  // In its own group, once it has exited: whether anything it started is still in the group
  // (what a killed launch leaves while its components stop). Reaps those that are ours (a
  // subreaper's). False when it has no group of its own.
  bool group_alive();
  // SIGKILL to what is left of its group, then waits (bounded) until it is gone.
  void kill_group_remnants();
  bool running() const { return pid_ > 0 && !exited_; }
  bool exited() const { return exited_; }
  std::string how_it_ended() const;  // "exit 0", "signal 9 (Killed)"
  bool clean_exit() const;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  double cpu_s() const;
  double rss_mb() const;
  int restarts = 0;

 private:
  std::string name_;
  std::vector<std::string> argv_;
  std::string log_path_;
  pid_t pid_ = -1;
  int in_fd_ = -1;
  LineInput out_;  // its stdout
  bool exited_ = false;
  int status_ = 0;
  rusage usage_{};
  double cpu_before_ = 0.0;  // of earlier incarnations, after a restart
  bool own_group_ = false;
};

}  // namespace tether::launch
