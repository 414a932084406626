#include "bench_util.h"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>

#include "runtime/dds/periodic_loop.h"

#ifndef TETHER_SOURCE_DIR
#define TETHER_SOURCE_DIR "."
#endif

namespace tether::bench {
namespace fs = std::filesystem;

std::atomic<bool> g_stop{false};

namespace {
void on_stop(int) {
  g_stop.store(true);
}
}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop;  // no SA_RESTART: a blocking read returns EINTR
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  signal(SIGPIPE, SIG_IGN);
}

Summary summarize(std::vector<double> v) {
  Summary s;
  s.n = v.size();
  if (v.empty()) {
    s.median = s.p99 = s.p999 = s.max = std::nan("");
    return s;
  }
  std::sort(v.begin(), v.end());
  auto rank = [&](double p) {
    const auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::min(v.size() - 1, i == 0 ? 0 : i - 1)];
  };
  s.median = rank(0.5);
  s.p99 = rank(0.99);
  s.p999 = rank(0.999);
  s.max = v.back();
  return s;
}

std::string fmt(double v, int decimals) {
  if (std::isnan(v)) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string self_dir() {
  char self[PATH_MAX] = {};
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw std::runtime_error("cannot read /proc/self/exe");
  return fs::path(std::string(self, static_cast<std::size_t>(n))).parent_path().string();
}

std::string default_qos_file() {
  return std::string(TETHER_SOURCE_DIR) + "/qos/tether.xml";
}
std::string default_deployment() {
  return std::string(TETHER_SOURCE_DIR) + "/deployment/paper.yaml";
}

int reap_child(pid_t pid, double timeout_s) {
  int status = 0;
  const std::int64_t until = dds::monotonic_ns() + static_cast<std::int64_t>(timeout_s * 1e9);
  bool termed = false;
  std::int64_t kill_at = 0;
  for (;;) {
    const pid_t r = waitpid(pid, &status, WNOHANG);
    if (r == pid) return status;
    if (r < 0) return status;  // already reaped
    const std::int64_t now = dds::monotonic_ns();
    if (!termed && (now > until || g_stop.load())) {
      kill(pid, SIGTERM);
      termed = true;
      kill_at = now + 2'000'000'000;
    }
    if (termed && now > kill_at) {
      std::cerr << "child " << pid << " did not stop: SIGKILL\n";
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    usleep(10'000);
  }
}

void clean_shm() {
  std::cerr << "running `fastdds shm clean` after a SIGKILL\n";
  if (std::system("fastdds shm clean >/dev/null 2>&1") != 0) {
    std::cerr << "fastdds shm clean failed\n";
  }
}

TetherRun tether_run(const std::string& deployment, double seconds, int domain,
                     const std::vector<std::string>& extra_sets) {
  TetherRun r;
  char tmpl[] = "/tmp/tether-dds-bench-XXXXXX";
  if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
  r.tmp = tmpl;
  r.folder = r.tmp + "/run";
  const std::string exe = self_dir() + "/tether";
  std::vector<std::string> args = {exe,
                                   "run",
                                   deployment,
                                   "--set",
                                   "duration_s=" + fmt(seconds, 3),
                                   "--set",
                                   "dds.domain=" + std::to_string(domain)};
  for (const std::string& s : extra_sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  for (const char* a : {"--out", r.folder.c_str(), "--quiet"}) args.emplace_back(a);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);

  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    dup2(STDERR_FILENO, STDOUT_FILENO);  // keep our stdout for the tables
    execv(exe.c_str(), argv.data());
    std::perror("execv tether");
    _exit(127);
  }
  // tether run stops its components itself on SIGTERM (reap_child sends it on g_stop).
  const int status = reap_child(pid, seconds + 60.0);
  if (status == -1) clean_shm();
  r.exit_status = status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  if (!fs::exists(r.folder + "/summary.json")) {
    remove_run(r);
    throw std::runtime_error("`tether run` wrote no summary.json (exit " +
                             std::to_string(r.exit_status) + ")");
  }
  return r;
}

void remove_run(const TetherRun& r) {
  std::error_code ec;
  if (!r.tmp.empty()) fs::remove_all(r.tmp, ec);
}

}  // namespace tether::bench
