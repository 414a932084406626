#include "runtime/dds/table_last_row.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace tether::dds {
namespace fs = std::filesystem;
namespace {

std::vector<std::string> read_columns(const fs::path& cols) {
  std::ifstream in(cols);
  std::string header;
  std::getline(in, header);
  std::vector<std::string> out;
  std::stringstream ss(header);
  for (std::string c; std::getline(ss, c, ',');) out.push_back(c);
  return out;
}

// The last committed row of one table file; found = false when it has none.
LastRow last_row_of(const fs::path& rows) {
  LastRow r;
  const std::vector<std::string> cols = read_columns(fs::path(rows).replace_extension(".cols"));
  if (cols.empty() || cols.front() != "k") return r;
  std::FILE* f = std::fopen(rows.c_str(), "rb");
  if (!f) return r;
  const std::size_t stride = cols.size() + 1;
  // Many rows per read: an hour's table is 3.6 M of them, and a restart waits for this.
  constexpr std::size_t kRowsPerRead = 8192;
  std::vector<double> chunk(stride * kRowsPerRead);
  std::vector<double> best;
  for (std::size_t n; (n = std::fread(chunk.data(), sizeof(double) * stride, kRowsPerRead, f));) {
    for (std::size_t i = 0; i < n; ++i) {
      const double* row = &chunk[i * stride];
      if (row[stride - 1] == 1.0 && (best.empty() || row[0] > best[0])) {
        best.assign(row, row + stride);
      }
    }
  }
  std::fclose(f);
  if (best.empty()) return r;
  r.found = true;
  r.k = static_cast<long>(best[0]);
  for (std::size_t c = 0; c < cols.size(); ++c) r.values[cols[c]] = best[c];
  return r;
}

}  // namespace

LastRow last_recorded_row(const std::string& spool_dir, const std::string& name, long own_pid) {
  LastRow newest;
  std::error_code ec;
  if (!fs::is_directory(spool_dir, ec)) return newest;
  const std::string prefix = "." + name + ".";
  const std::string own = prefix + std::to_string(own_pid);
  for (const auto& e : fs::directory_iterator(spool_dir, ec)) {
    const std::string f = e.path().filename().string();
    if (f.rfind(prefix, 0) != 0 || e.path().extension() != ".rows") continue;
    const std::string stem = f.substr(0, f.size() - 5);
    if (stem == own || stem.rfind(own + ".", 0) == 0) continue;  // our own tables
    const LastRow r = last_row_of(e.path());
    if (r.found && r.k > newest.k) newest = r;
  }
  return newest;
}

}  // namespace tether::dds
