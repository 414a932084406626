// Writing a component's table as CSV after the run: the hour-long soak's controller table is
// 3.6 M rows of 25 numbers, and the launcher allows 10 s per million ticks for the writing
// (launch/launcher.h). Table::write_csv (std::to_chars) against the fprintf("%.10g") it
// replaced, on tmpfs so the disk does not enter. Items per second are numbers written.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "runtime/dds/table.h"

namespace {

constexpr long kRows = 100000;
constexpr std::size_t kCols = 25;

std::string out_path() {
  return "/dev/shm/tether-bench-table-" + std::to_string(getpid()) + ".csv";
}

tether::dds::Table& table() {
  static tether::dds::Table* t = [] {
    std::vector<std::string> cols;
    for (std::size_t c = 0; c < kCols; ++c) cols.push_back("c" + std::to_string(c));
    auto* tab = new tether::dds::Table(cols, kRows);
    for (long k = 0; k < kRows; ++k) {
      double* r = tab->row(k);
      // Values like a controller's: times, millimetres, forces, parameters.
      for (std::size_t c = 0; c < kCols; ++c)
        r[c] = std::sin(0.001 * k + c) * std::pow(10.0, c % 7 - 3);
    }
    return tab;
  }();
  return *t;
}

void BM_TableCsvToChars(benchmark::State& state) {
  tether::dds::Table& t = table();
  for (auto _ : state) benchmark::DoNotOptimize(t.write_csv(out_path()));
  std::remove(out_path().c_str());
  state.SetItemsProcessed(state.iterations() * kRows * static_cast<long>(kCols));
}
BENCHMARK(BM_TableCsvToChars)->Unit(benchmark::kMillisecond);

// The previous writer, kept here as the reference.
void BM_TableCsvFprintf(benchmark::State& state) {
  std::vector<double> v(static_cast<std::size_t>(kRows) * kCols);
  for (long k = 0; k < kRows; ++k) {
    for (std::size_t c = 0; c < kCols; ++c)
      v[k * kCols + c] = std::sin(0.001 * k + c) * std::pow(10.0, c % 7 - 3);
  }
  for (auto _ : state) {
    std::FILE* f = std::fopen(out_path().c_str(), "w");
    for (long k = 0; k < kRows; ++k) {
      for (std::size_t c = 0; c < kCols; ++c)
        std::fprintf(f, "%s%.10g", c ? "," : "", v[k * kCols + c]);
      std::fprintf(f, "\n");
    }
    std::fclose(f);
  }
  std::remove(out_path().c_str());
  state.SetItemsProcessed(state.iterations() * kRows * static_cast<long>(kCols));
}
BENCHMARK(BM_TableCsvFprintf)->Unit(benchmark::kMillisecond);

}  // namespace
