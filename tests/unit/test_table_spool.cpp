// Spools of launchers that are gone are removed at the next start; a live one never is, not
// even when its pid means nothing here (another pid namespace): its lock says it is alive.
#include <gtest/gtest.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "runtime/dds/table.h"
#include "runtime/launch/table_spool.h"

namespace tether::launch {
namespace {
namespace fs = std::filesystem;

// A pid that was just used and is not running any more.
pid_t dead_pid() {
  const pid_t p = fork();
  if (p == 0) _exit(0);
  waitpid(p, nullptr, 0);
  return p;
}

fs::path spool(const fs::path& root, long pid, bool lock_file, std::size_t bytes = 0) {
  fs::path d = root / (dds::kTableSpoolPrefix + std::to_string(pid));
  fs::create_directories(d);
  if (lock_file) std::ofstream(d / ".lock").put('\n');
  if (bytes) std::ofstream(d / "controller-1.rows") << std::string(bytes, 'x');
  return d;
}

TEST(TableSpool, OrphansAreRemovedAndLiveSpoolsKept) {
  const fs::path root =
      fs::temp_directory_path() / ("tether-spool-test-" + std::to_string(getpid()));
  fs::remove_all(root);
  fs::create_directories(root);
  const fs::path gone = spool(root, dead_pid(), true, 1'000'000);
  const fs::path old_style = spool(root, dead_pid(), false);
  // A launcher in another pid namespace: its pid is not running here, but it holds the lock.
  const fs::path elsewhere = spool(root, dead_pid(), true);
  const int held = ::open((elsewhere / ".lock").c_str(), O_RDONLY);
  ASSERT_EQ(::flock(held, LOCK_EX), 0);
  // A launcher between creating its lock file and locking it: running, lock free.
  const fs::path starting = spool(root, getppid(), true);
  const fs::path not_ours = root / (std::string(dds::kTableSpoolPrefix) + "abc");
  fs::create_directories(not_ours);
  {
    const TableSpool live((root / (dds::kTableSpoolPrefix + std::to_string(getpid()))).string());

    const std::vector<RemovedSpool> removed = remove_orphan_spools(root.string());
    std::vector<std::string> dirs;
    dirs.reserve(removed.size());
    for (const RemovedSpool& r : removed) dirs.push_back(r.dir);
    std::sort(dirs.begin(), dirs.end());
    std::vector<std::string> expected = {gone.string(), old_style.string()};
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(dirs, expected);
    for (const RemovedSpool& r : removed) {
      if (r.dir == gone.string()) {
        EXPECT_NEAR(r.megabytes, 1.0, 0.01);
      }
    }
    EXPECT_FALSE(fs::exists(gone));
    EXPECT_FALSE(fs::exists(old_style));
    EXPECT_TRUE(fs::exists(elsewhere));
    EXPECT_TRUE(fs::exists(starting));
    EXPECT_TRUE(fs::exists(not_ours));
    EXPECT_TRUE(fs::exists(live.dir()));
  }
  EXPECT_FALSE(fs::exists(root / (dds::kTableSpoolPrefix + std::to_string(getpid()))))
      << "a spool is removed with its launcher";
  ::close(held);
  // Released: now it is an orphan too.
  const std::vector<RemovedSpool> later = remove_orphan_spools(root.string());
  ASSERT_EQ(later.size(), 1u);
  EXPECT_EQ(later[0].dir, elsewhere.string());
  fs::remove_all(root);
}

TEST(TableSpool, ASecondLauncherCannotTakeALiveSpool) {
  const fs::path d = fs::temp_directory_path() / ("tether-spool-lock-" + std::to_string(getpid()));
  const TableSpool first(d.string());
  try {
    const TableSpool second(d.string());
    FAIL() << "the lock was taken twice";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(d.string() + "/.lock"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tether::launch
