// The launcher's spool of component tables in tmpfs (dds/table.h): created at start, held
// with a lock for the launcher's life, removed at its end. A launcher that is itself killed
// (kill -9, the end of the session that started it) cannot remove its spool, and an hour's
// tables are gigabytes of RAM in /dev/shm; so every launcher first removes the spools whose
// launcher is not running and whose lock nobody holds. Both, since a launcher in another pid
// namespace that shares /dev/shm has a pid that means nothing here, but holds its lock.
#pragma once

#include <string>
#include <vector>

namespace tether::launch {

class TableSpool {
 public:
  // Creates `dir` and takes its lock. Throws std::runtime_error naming the path.
  explicit TableSpool(std::string dir);
  ~TableSpool();  // removes the spool and releases the lock
  TableSpool(const TableSpool&) = delete;
  TableSpool& operator=(const TableSpool&) = delete;
  const std::string& dir() const { return dir_; }

 private:
  std::string dir_;
  int lock_fd_ = -1;
};

// Removes every `<root>/tether-tables-<pid>` folder whose pid is not running and whose lock
// is not held. Returns the folders removed, with their size.
struct RemovedSpool {
  std::string dir;
  double megabytes = 0.0;
};
std::vector<RemovedSpool> remove_orphan_spools(const std::string& root);

}  // namespace tether::launch
