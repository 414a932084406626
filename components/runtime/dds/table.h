// A preallocated table of doubles, one row per tick, written to CSV after the run: the loop
// only stores numbers, it never formats or touches a file.
#pragma once

#include <cstdio>
#include <string>
#include <vector>

namespace tether::dds {

class Table {
 public:
  Table(std::vector<std::string> columns, long rows)
      : columns_(std::move(columns)), data_(columns_.size() * static_cast<std::size_t>(rows + 1)) {}
  double* row(long k) {
    const std::size_t at = columns_.size() * static_cast<std::size_t>(k);
    if (at + columns_.size() > data_.size()) return nullptr;
    if (k + 1 > used_) used_ = k + 1;
    if (k < first_) first_ = k;
    return &data_[at];
  }
  bool write_csv(const std::string& path) const {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) return false;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      std::fprintf(f, "%s%s", c ? "," : "", columns_[c].c_str());
    }
    std::fprintf(f, "\n");
    for (long k = first_; k < used_; ++k) {
      for (std::size_t c = 0; c < columns_.size(); ++c) {
        std::fprintf(f, "%s%.10g", c ? "," : "",
                     data_[columns_.size() * static_cast<std::size_t>(k) + c]);
      }
      std::fprintf(f, "\n");
    }
    return std::fclose(f) == 0;
  }

 private:
  std::vector<std::string> columns_;
  std::vector<double> data_;
  long used_ = 0;
  long first_ = 1L << 62;  // a restarted component records from the tick it joined at
};

}  // namespace tether::dds
