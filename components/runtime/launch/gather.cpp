#include "runtime/launch/gather.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>

#include "runtime/launch/component_names.h"
#include "runtime/launch/process_set.h"

namespace tether::launch {
namespace fs = std::filesystem;

namespace {

int run_with(const std::vector<std::string>& argv, const std::string& in_path,
             const std::string& out_path, const std::string& err_path, double timeout_s) {
  std::vector<std::string> copy = argv;
  std::vector<char*> a;
  a.reserve(copy.size() + 1);
  for (auto& s : copy) a.push_back(s.data());
  a.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) return -1;
  if (pid == 0) {
    setpgid(0, 0);
    const int out = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(err_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
    const int in = open(in_path.c_str(), O_RDONLY);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    execvp(a[0], a.data());
    _exit(127);
  }
  setpgid(pid, pid);
  const std::int64_t until = monotonic_now_ns() + static_cast<std::int64_t>(timeout_s * 1e9);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (monotonic_now_ns() > until) {
      kill(-pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    poll(nullptr, 0, 10);
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

int run_to_file(const std::vector<std::string>& argv, const std::string& out_path,
                const std::string& err_path, double timeout_s) {
  return run_with(argv, "/dev/null", out_path, err_path, timeout_s);
}

int run_with_input(const std::vector<std::string>& argv, const std::string& in_path,
                   const std::string& err_path, double timeout_s) {
  return run_with(argv, in_path, "/dev/null", err_path, timeout_s);
}

namespace {

std::vector<std::string> through(const HostPart& p, std::initializer_list<std::string> command) {
  std::vector<std::string> argv = p.host->runner;
  argv.insert(argv.end(), command);
  return argv;
}

}  // namespace

std::string fetch_part(const runtime::Deployment& d, const HostPart& p,
                       const runtime::RunFolder& folder) {
  const std::string& name = p.host->name;
  const fs::path part = fs::path(folder.file("hosts")) / name;
  const std::string tar = folder.file("hosts/" + name + ".tar");
  std::error_code ec;
  if (run_to_file(through(p, {"tar", "-C", p.remote_part(), "-cf", "-", "."}), tar, p.log_path,
                  60.0) != 0) {
    fs::remove(tar, ec);
    return "host " + name + ": could not copy " + p.remote_part() + " back through '" +
           p.host->runner_text + "'";
  }
  fs::create_directories(part);
  const int untar =
      run_to_file({"tar", "-xf", tar, "-C", part.string()}, "/dev/null", p.log_path, 60.0);
  fs::remove(tar, ec);
  if (untar != 0) {
    fs::remove_all(part, ec);
    return "host " + name + ": its run folder part is not a valid tar";
  }
  for (const std::string& c : component_names(d, p.host)) {
    for (const char* ext : {".csv", ".json", ".process.json"}) {
      fs::rename(part / (c + ext), fs::path(folder.file(c + ext)), ec);
    }
  }
  return "";
}

std::string remove_part(const HostPart& p) {
  // A few tries: on a host whose launch died, its components may still be writing their
  // last files (they stop on their launch's death), which makes one `rm -rf` fail. Not
  // after a runner that hung: that would only hang again.
  for (int attempt = 0; attempt < 5; ++attempt) {
    if (attempt > 0) poll(nullptr, 0, 200);
    const int rc =
        run_to_file(through(p, {"rm", "-rf", p.remote_dir}), "/dev/null", p.log_path, 30.0);
    if (rc == 0) return "";
    if (rc < 0) break;
  }
  return "host " + p.host->name + ": could not remove " + p.remote_dir + " through '" +
         p.host->runner_text + "'";
}

}  // namespace tether::launch
