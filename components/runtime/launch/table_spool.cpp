#include "runtime/launch/table_spool.h"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "runtime/dds/table.h"

namespace tether::launch {
namespace fs = std::filesystem;
namespace {

constexpr const char* kLockFile = ".lock";

double megabytes_in(const fs::path& dir) {
  std::error_code ec;
  double bytes = 0.0;
  for (const auto& e : fs::recursive_directory_iterator(dir, ec)) {
    if (e.is_regular_file(ec)) bytes += static_cast<double>(e.file_size(ec));
  }
  return bytes / 1e6;
}

// True when the pid in the spool's name is not running here and nobody holds its lock. Both:
// the lock alone would remove the spool of a launcher between creating its lock file and
// taking the lock; the pid alone would remove the live spool of a launcher in another pid
// namespace sharing /dev/shm. A spool without a lock file (an older launcher's) goes by pid.
bool orphaned(const fs::path& dir, const std::string& pid_text) {
  char* end = nullptr;
  const long pid = std::strtol(pid_text.c_str(), &end, 10);
  if (end == pid_text.c_str() || *end != '\0' || pid <= 0) return false;  // not ours
  if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) return false;
  const std::string lock = (dir / kLockFile).string();
  const int fd = ::open(lock.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return errno == ENOENT;
  const bool free = ::flock(fd, LOCK_EX | LOCK_NB) == 0;
  ::close(fd);
  return free;
}

}  // namespace

TableSpool::TableSpool(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(dir_ + ": cannot create the table spool: " + ec.message());
  const std::string lock = dir_ + "/" + kLockFile;
  lock_fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0600);
  if (lock_fd_ < 0 || ::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
    const std::string why = std::strerror(errno);
    if (lock_fd_ >= 0) ::close(lock_fd_);
    throw std::runtime_error(lock + ": cannot lock the table spool: " + why);
  }
}

TableSpool::~TableSpool() {
  std::error_code ec;
  fs::remove_all(dir_, ec);
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

std::vector<RemovedSpool> remove_orphan_spools(const std::string& root) {
  std::vector<RemovedSpool> removed;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(root, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(dds::kTableSpoolPrefix, 0) != 0 || !e.is_directory(ec)) continue;
    if (!orphaned(e.path(), name.substr(std::strlen(dds::kTableSpoolPrefix)))) continue;
    const double mb = megabytes_in(e.path());
    fs::remove_all(e.path(), ec);
    if (!ec) removed.push_back({e.path().string(), mb});
  }
  return removed;
}

}  // namespace tether::launch
