// recording.csv is formatted on the writer's own thread, from blocks of rows the simulator
// hands over. The file must hold every row, in order, each cell as printf would write it, for
// row counts on and across the block boundaries and for a writer destroyed without close().
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "../support/paper.h"
#include "../support/text_file.h"
#include "runtime/record/csv_writer.h"

namespace tether {
namespace {

using test::read_text;

using runtime::Column;
using runtime::CsvWriter;
using runtime::RecordingLayout;

// The text printf gives each cell: %.6f for t, 0/1 for flags, %.17g for exact values
// (their shortest round trip is not printf's, so those are compared as numbers below), and
// %.10g for the rest.
std::string printf_cell(const Column& c, double v) {
  char buf[64];
  if (c.source == Column::Source::kTime) {
    std::snprintf(buf, sizeof buf, "%.6f", v);
  } else if (c.format == fw::SignalFormat::kFlag) {
    std::snprintf(buf, sizeof buf, "%d", v != 0.0 ? 1 : 0);
  } else {
    std::snprintf(buf, sizeof buf, "%.10g", v);
  }
  return buf;
}

std::vector<std::vector<double>> random_rows(std::size_t rows, std::size_t cols) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-12, 6);
  std::vector<std::vector<double>> out(rows, std::vector<double>(cols));
  for (std::size_t r = 0; r < rows; ++r) {
    out[r][0] = static_cast<double>(r) * 1e-3;
    for (std::size_t c = 1; c < cols; ++c) out[r][c] = std::ldexp(mantissa(rng), exponent(rng));
  }
  return out;
}

// Splits the file into lines of cells.
std::vector<std::vector<std::string>> cells(const std::string& text) {
  std::vector<std::vector<std::string>> out(1);
  std::string cell;
  for (char ch : text) {
    if (ch == ',' || ch == '\n') {
      out.back().push_back(cell);
      cell.clear();
      if (ch == '\n') out.emplace_back();
    } else {
      cell += ch;
    }
  }
  out.pop_back();  // after the last newline
  return out;
}

void expect_file_holds(const std::string& path, const RecordingLayout& layout,
                       const std::vector<std::vector<double>>& rows) {
  const auto lines = cells(read_text(path));
  ASSERT_EQ(lines.size(), rows.size() + 1) << path;
  const auto& cols = layout.columns();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    ASSERT_EQ(lines[r + 1].size(), cols.size()) << "row " << r;
    for (std::size_t c = 0; c < cols.size(); ++c) {
      if (cols[c].format == fw::SignalFormat::kExact && cols[c].source != Column::Source::kTime) {
        ASSERT_EQ(std::stod(lines[r + 1][c]), rows[r][c]) << "row " << r << " " << cols[c].name;
      } else {
        ASSERT_EQ(lines[r + 1][c], printf_cell(cols[c], rows[r][c]))
            << "row " << r << " " << cols[c].name;
      }
    }
  }
}

class CsvWriterTest : public ::testing::Test {
 protected:
  runtime::Deployment d = test::paper_deployment();
  runtime::LockstepExecutor exec{d};
  void SetUp() override {
    dir = std::filesystem::temp_directory_path() /
          ("tether-csv-writer-" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  void TearDown() override { std::filesystem::remove_all(dir); }
  std::filesystem::path dir;
};

// 0 rows, fewer than a block, exactly one and four blocks (512 rows each, every block in use
// at once), and enough for the producer to wrap the blocks several times.
TEST_F(CsvWriterTest, EveryRowInOrderAsPrintfWritesIt) {
  const RecordingLayout& layout = exec.layout();
  for (std::size_t n : {0u, 1u, 511u, 512u, 513u, 2048u, 2049u, 9000u}) {
    const std::string path = (dir / ("r" + std::to_string(n) + ".csv")).string();
    const auto rows = random_rows(n, layout.size());
    CsvWriter w(path, layout);
    for (const auto& r : rows) w.write(r.data());
    w.close();
    expect_file_holds(path, layout, rows);
  }
}

// A writer that goes out of scope without close() (an exception unwinding a run) still
// leaves every row it was given in the file.
TEST_F(CsvWriterTest, RowsReachTheFileWithoutClose) {
  const RecordingLayout& layout = exec.layout();
  const std::string path = (dir / "unclosed.csv").string();
  const auto rows = random_rows(1500, layout.size());
  {
    CsvWriter w(path, layout);
    for (const auto& r : rows) w.write(r.data());
  }
  expect_file_holds(path, layout, rows);
}

// A file that takes no data (a full disk: /dev/full fails every write) is an error at close(),
// naming the file, also when the writes failed on the formatting thread.
TEST_F(CsvWriterTest, AWriteThatFailsIsAnErrorAtClose) {
  if (!std::filesystem::is_character_file("/dev/full")) GTEST_SKIP() << "no /dev/full here";
  const RecordingLayout& layout = exec.layout();
  // About 4 MB of text: more than the 1 MB buffer, so the formatting thread writes too.
  const auto rows = random_rows(9000, layout.size());
  CsvWriter w("/dev/full", layout);
  for (const auto& r : rows) w.write(r.data());
  try {
    w.close();
    ADD_FAILURE() << "close() on /dev/full did not throw";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/full"), std::string::npos) << e.what();
  }
}

// Nothing formats a row written after close(): it is refused, not lost.
TEST_F(CsvWriterTest, ARowAfterCloseIsRefused) {
  const RecordingLayout& layout = exec.layout();
  const auto rows = random_rows(1, layout.size());
  CsvWriter w((dir / "closed.csv").string(), layout);
  w.write(rows[0].data());
  w.close();
  EXPECT_THROW(w.write(rows[0].data()), std::logic_error);
}

}  // namespace
}  // namespace tether
