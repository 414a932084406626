#include "runtime/launch/table_recovery.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace tether::launch {
namespace fs = std::filesystem;
namespace {

// Rows by tick, dense: present[k] says whether row k holds data.
struct Rows {
  std::string header;
  std::size_t cols = 0;
  std::vector<double> data;
  std::vector<char> present;
  void put(long k, const double* r) {
    if (k < 0) return;
    const auto i = static_cast<std::size_t>(k);
    if (present.size() <= i) {
      present.resize(i + 1, 0);
      data.resize((i + 1) * cols, 0.0);
    }
    if (present[i]) return;  // a later incarnation's row wins
    present[i] = 1;
    std::memcpy(&data[i * cols], r, cols * sizeof(double));
  }
};

std::size_t count_cols(const std::string& header) {
  std::size_t n = header.empty() ? 0 : 1;
  for (char c : header) n += c == ',' ? 1 : 0;
  return n;
}

// One CSV line into `r`: exactly r.size() numbers, each taken whole. A line cut short (its
// writer killed in the middle of it) fails: a number may be cut, or fields missing.
bool parse_row(const std::string& line, std::vector<double>& r) {
  const char* p = line.c_str();
  const char* const stop = p + line.size();
  for (std::size_t c = 0; c < r.size(); ++c) {
    char* end = nullptr;
    r[c] = std::strtod(p, &end);
    if (end == p) return false;
    const bool last = c + 1 == r.size();
    if (last ? end != stop : *end != ',') return false;
    p = end + 1;
  }
  return true;
}

// The rows of a component's CSV. A process killed while writing it leaves it cut anywhere:
// only whole lines (ended by a newline) that parse whole are taken; the rest of its rows are
// in its table file, which it removes only after a complete write.
void read_csv(const std::string& path, Rows& rows) {
  std::ifstream in(path);
  std::string line;
  if (!std::getline(in, line) || in.eof()) return;  // not even a whole header
  std::vector<double> r(rows.cols);
  // getline at the end of the file without a newline sets eof: that line was cut.
  while (std::getline(in, line) && !in.eof()) {
    if (parse_row(line, r)) rows.put(std::lround(r[0]), r.data());
  }
}

}  // namespace

int recover_tables(const std::string& run_dir, const std::string& spool_dir) {
  if (!fs::is_directory(spool_dir)) return 0;
  // Leftovers: .<name>.<pid>[.<n>].rows with its .cols beside it.
  std::map<std::string, std::vector<fs::path>> by_name;
  for (const auto& e : fs::directory_iterator(spool_dir)) {
    const std::string f = e.path().filename().string();
    if (f.size() > 6 && f[0] == '.' && f.compare(f.size() - 5, 5, ".rows") == 0) {
      by_name[f.substr(1, f.find('.', 1) - 1)].push_back(e.path());
    }
  }
  int recovered = 0;
  for (auto& [name, files] : by_name) {
    const std::string csv = run_dir + "/" + name + ".csv";
    Rows rows;
    std::string header;
    {
      std::ifstream c(fs::path(files.front()).replace_extension(".cols"));
      std::getline(c, header);
    }
    rows.header = header;
    rows.cols = count_cols(header);
    if (rows.cols == 0) continue;
    read_csv(csv, rows);  // the last incarnation's own table first
    // Then the killed ones, the most recent (highest mtime) first.
    std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
      return fs::last_write_time(a) > fs::last_write_time(b);
    });
    for (const fs::path& f : files) {
      std::FILE* in = std::fopen(f.c_str(), "rb");
      if (!in) throw std::runtime_error(f.string() + ": cannot open");
      const std::size_t stride = rows.cols + 1;
      std::vector<double> r(stride);
      while (std::fread(r.data(), sizeof(double), stride, in) == stride) {
        if (r[stride - 1] == 1.0) rows.put(std::lround(r[0]), r.data());
      }
      std::fclose(in);
      ++recovered;
    }
    std::FILE* out = std::fopen((csv + ".tmp").c_str(), "w");
    if (!out) throw std::runtime_error(csv + ": cannot write");
    std::fprintf(out, "%s\n", header.c_str());
    for (std::size_t k = 0; k < rows.present.size(); ++k) {
      if (!rows.present[k]) continue;
      for (std::size_t c = 0; c < rows.cols; ++c) {
        std::fprintf(out, "%s%.10g", c ? "," : "", rows.data[k * rows.cols + c]);
      }
      std::fputc('\n', out);
    }
    if (std::fclose(out) != 0) throw std::runtime_error(csv + ": write failed");
    fs::rename(csv + ".tmp", csv);
    for (const fs::path& f : files) {
      fs::remove(f);
      fs::remove(fs::path(f).replace_extension(".cols"));
    }
  }
  return recovered;
}

}  // namespace tether::launch
