// A component's table lives in a file mapping: when its process dies without writing its CSV
// (kill -9), the launcher recovers the rows it had stored.
#include "runtime/launch/table_recovery.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>

#include "runtime/dds/table.h"
#include "runtime/dds/table_last_row.h"

namespace tether {
namespace {
namespace fs = std::filesystem;

std::vector<std::string> lines(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(TableCsv, NumbersAreWrittenAsPrintfTenSignificantDigits) {
  const fs::path path =
      fs::path(::testing::TempDir()) / ("tether-table-csv-" + std::to_string(getpid()) + ".csv");
  const double values[] = {0.0,
                           -0.0,
                           0.1,
                           -1.0 / 3.0,
                           123456789012.0,
                           1e-300,
                           -2.5e-7,
                           std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::infinity(),
                           1e308,
                           42.0};
  constexpr long kRows = 40000;  // more than one 1 MiB buffer of text
  std::vector<std::string> cols;
  for (std::size_t c = 0; c < std::size(values); ++c) cols.push_back("c" + std::to_string(c));
  dds::Table t(cols, kRows);
  for (long k = 0; k < kRows; ++k) {
    double* r = t.row(k);
    for (std::size_t c = 0; c < std::size(values); ++c) r[c] = values[(c + k) % std::size(values)];
  }
  ASSERT_TRUE(t.write_csv(path.string()));
  const std::vector<std::string> got = lines(path);
  ASSERT_EQ(got.size(), static_cast<std::size_t>(kRows) + 1);
  EXPECT_EQ(got[0], "c0,c1,c2,c3,c4,c5,c6,c7,c8,c9,c10");
  for (long k = 0; k < kRows; ++k) {
    std::string want;
    char b[64];
    for (std::size_t c = 0; c < std::size(values); ++c) {
      std::snprintf(b, sizeof b, "%s%.10g", c ? "," : "", values[(c + k) % std::size(values)]);
      want += b;
    }
    ASSERT_EQ(got[static_cast<std::size_t>(k) + 1], want) << "row " << k;
  }
  fs::remove(path);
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
      t.commit(k);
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
      t.commit(k);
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

// A kill between filling a row and marking it leaves a row that must never be taken for data.
TEST(TableRecovery, ARowFilledButNotCommittedIsNeverRecovered) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("tether-partial-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  {
    dds::Table::backing_prefix() = (dir / ".master.300").string();
    dds::Table t({"k", "x"}, 10);
    for (long k = 0; k < 3; ++k) {
      double* r = t.row(k);
      r[0] = static_cast<double>(k);
      r[1] = 1.0 + static_cast<double>(k);
      t.commit(k);
    }
    double* r = t.row(3);  // "killed" here: filled, never committed
    r[0] = 3.0;
    r[1] = 99.0;
  }
  dds::Table::backing_prefix().clear();
  const dds::LastRow last = dds::last_recorded_row(dir.string(), "master", 301);
  ASSERT_TRUE(last.found);
  EXPECT_EQ(last.k, 2);
  EXPECT_EQ(last.at("x", 0.0), 3.0);
  EXPECT_EQ(launch::recover_tables(dir.string(), dir.string()), 1);
  const auto l = lines(dir / "master.csv");
  ASSERT_EQ(l.size(), 4u) << "header + the three committed rows, not the partial one";
  EXPECT_EQ(l[3], "2,3");
  fs::remove_all(dir);
}

TEST(TableRecovery, TheLastRecordedRowIsTheNewestOfAnotherIncarnationNeverOurOwn) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("tether-last-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto fill = [&](const std::string& stem, long from, long to, double base) {
    dds::Table::backing_prefix() = (dir / stem).string();
    dds::Table t({"k", "t", "x"}, 20);
    for (long k = from; k <= to; ++k) {
      double* r = t.row(k);
      r[0] = static_cast<double>(k);
      r[1] = 1e-3 * static_cast<double>(k);
      r[2] = base + static_cast<double>(k);
      t.commit(k);
    }
  };
  fill(".slave.10", 0, 5, 100.0);    // killed first
  fill(".slave.11", 8, 12, 200.0);   // restarted, killed again
  fill(".slave.12", 15, 17, 300.0);  // the process asking: its own rows do not count
  fill(".slaveX.13", 0, 19, 400.0);  // another component whose name starts alike
  dds::Table::backing_prefix().clear();
  const dds::LastRow last = dds::last_recorded_row(dir.string(), "slave", 12);
  ASSERT_TRUE(last.found);
  EXPECT_EQ(last.k, 12);
  EXPECT_EQ(last.at("x", 0.0), 212.0);
  EXPECT_DOUBLE_EQ(last.at("t", 0.0), 0.012);
  EXPECT_FALSE(dds::last_recorded_row(dir.string(), "master", 12).found);
  EXPECT_FALSE(dds::last_recorded_row((dir / "none").string(), "slave", 12).found);
  fs::remove_all(dir);
}

// A process killed -9 while writing its final CSV leaves the CSV cut anywhere and its table
// file in place (removed only after a complete write): recovery takes every row whole, from
// the table where the CSV was cut, and never the cut line, whether the cut falls inside a
// number, after a comma or at a line's end.
TEST(TableRecovery, AProcessKilledWhileWritingItsCsvLosesNoRowAndNoCutRowIsTaken) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("tether-cut-" + std::to_string(getpid()));
  constexpr long kRows = 3000;
  const auto value = [](long k) { return 0.25 * static_cast<double>(k) + 0.123456789; };
  for (const char* cut_after : {"1500,375.12", "1500,", "1500,375.1234568\n"}) {
    fs::remove_all(dir);
    fs::create_directories(dir);
    std::string whole;
    {
      dds::Table::backing_prefix() = (dir / ".slave.700").string();
      dds::Table t({"k", "x"}, kRows);  // the dying process's table, in its file
      dds::Table::backing_prefix().clear();
      dds::Table same({"k", "x"}, kRows);  // plain memory: the CSV its write would give
      for (long k = 0; k < kRows; ++k) {
        for (dds::Table* tab : {&t, &same}) {
          double* r = tab->row(k);
          r[0] = static_cast<double>(k);
          r[1] = value(k);
          tab->commit(k);
        }
      }
      ASSERT_TRUE(same.write_csv((dir / "full.csv").string()));
      std::ifstream in(dir / "full.csv");
      whole.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }  // "killed": its table stays, its CSV was written up to the cut
    const std::size_t at = whole.find(cut_after);
    ASSERT_NE(at, std::string::npos) << cut_after;
    std::ofstream(dir / "slave.csv") << whole.substr(0, at + std::strlen(cut_after));
    ASSERT_EQ(launch::recover_tables(dir.string(), dir.string()), 1);
    const auto l = lines(dir / "slave.csv");
    ASSERT_EQ(l.size(), static_cast<std::size_t>(kRows) + 1) << cut_after;
    EXPECT_EQ(l[1501], "1500,375.1234568") << cut_after;
    std::ifstream in(dir / "slave.csv");
    const std::string got((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(got, whole) << "recovered as the complete write would have written it";
  }
  fs::remove_all(dir);
}

// A restarted process allocates and populates its table only from the row after its
// predecessor's last one (an hour's whole table held a restarted device for a second): the
// rows before stay a hole, which reads back as uncommitted, and what both incarnations
// committed comes back whole.
TEST(TableRecovery, ARestartedTableStartsAfterItsPredecessorsLastRowAndRecoversWhole) {
  const fs::path dir =
      fs::path(::testing::TempDir()) / ("tether-restarted-" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  constexpr long kRows = 400'000;  // 4.8 MB a table
  constexpr long kKilledAt = 200'000;
  {
    dds::Table::backing_prefix() = (dir / ".master.500").string();
    dds::Table t({"k", "x"}, kRows);
    for (long k = 0; k < kKilledAt; ++k) {
      double* r = t.row(k);
      r[0] = static_cast<double>(k);
      r[1] = 0.5 * static_cast<double>(k);
      t.commit(k);
    }
  }
  // Found across many reads of the file (it reads thousands of rows at a time).
  const dds::LastRow last = dds::last_recorded_row(dir.string(), "master", 501);
  ASSERT_TRUE(last.found);
  ASSERT_EQ(last.k, kKilledAt - 1);
  {
    dds::Table::backing_prefix() = (dir / ".master.501").string();
    dds::Table t({"k", "x"}, kRows, last.k + 1);
    // Its file: .master.501[.n].rows (a process's later tables get a number).
    fs::path rows;
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string f = e.path().filename().string();
      if (f.rfind(".master.501", 0) == 0 && e.path().extension() == ".rows") rows = e.path();
    }
    struct stat st {};
    ASSERT_EQ(::stat(rows.c_str(), &st), 0);
    const double allocated = 512.0 * static_cast<double>(st.st_blocks);
    EXPECT_LT(allocated, 0.6 * static_cast<double>(st.st_size)) << "the first half is a hole";
    EXPECT_GT(allocated, 0.4 * static_cast<double>(st.st_size));
    for (long k : {kKilledAt + 10, kKilledAt + 11, kRows - 1}) {
      double* r = t.row(k);
      ASSERT_NE(r, nullptr);
      r[0] = static_cast<double>(k);
      r[1] = -1.0;
      t.commit(k);
    }
  }  // "killed" again: no CSV
  dds::Table::backing_prefix().clear();
  EXPECT_EQ(launch::recover_tables(dir.string(), dir.string()), 2) << "both incarnations";
  const auto l = lines(dir / "master.csv");
  ASSERT_EQ(l.size(), static_cast<std::size_t>(kKilledAt) + 4) << "header, both incarnations";
  EXPECT_EQ(l[1], "0,0");
  EXPECT_EQ(l[static_cast<std::size_t>(kKilledAt)], "199999,99999.5");
  EXPECT_EQ(l[static_cast<std::size_t>(kKilledAt) + 1], "200010,-1");
  EXPECT_EQ(l.back(), "399999,-1");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tether
