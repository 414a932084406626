// A component's table lives in a file mapping: when its process dies without writing its CSV
// (kill -9), the launcher recovers the rows it had stored.
#include "runtime/launch/table_recovery.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "runtime/dds/table.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(TableRecovery, RowsOfAKilledIncarnationAreMergedUnderTheLastOnes) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("tether-recovery-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    // The first incarnation: rows 0..4, then it "dies": no CSV, its mapping stays.
    dds::Table::backing_prefix() = (dir / ".slave.100").string();
    dds::Table t({"k", "x"}, 10);
    for (long k = 0; k < 5; ++k) {
      double* r = t.row(k);
      r[0] = static_cast<double>(k);
      r[1] = 10.0 + static_cast<double>(k);
    }
  }
  ASSERT_TRUE(fs::exists(dir / ".slave.100.rows"));
  {
    // The restarted one joins at tick 7 and finishes cleanly.
    dds::Table::backing_prefix() = (dir / ".slave.200").string();
    dds::Table t({"k", "x"}, 10);
    for (long k = 7; k <= 9; ++k) {
      double* r = t.row(k);
      r[0] = static_cast<double>(k);
      r[1] = 20.0 + static_cast<double>(k);
    }
    ASSERT_TRUE(t.write_csv((dir / "slave.csv").string()));
  }
  dds::Table::backing_prefix().clear();
  EXPECT_FALSE(fs::exists(dir / ".slave.200.rows"));  // a clean finish leaves nothing
  EXPECT_EQ(launch::recover_tables(dir.string(), dir.string()), 1);
  const auto l = lines(dir / "slave.csv");
  ASSERT_EQ(l.size(), 9u) << "header + rows 0-4 + rows 7-9";
  EXPECT_EQ(l[0], "k,x");
  EXPECT_EQ(l[1], "0,10");
  EXPECT_EQ(l[5], "4,14");
  EXPECT_EQ(l[6], "7,27");
  EXPECT_EQ(l[8], "9,29");
  EXPECT_FALSE(fs::exists(dir / ".slave.100.rows"));
  EXPECT_FALSE(fs::exists(dir / ".slave.100.cols"));
  EXPECT_EQ(launch::recover_tables(dir.string(), dir.string()), 0);
  EXPECT_EQ(launch::recover_tables(dir.string(), (dir / "none").string()), 0);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tether
