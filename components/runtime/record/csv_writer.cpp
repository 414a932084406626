#include "runtime/record/csv_writer.h"

#include "runtime/record/columns_meta.h"

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace tether::runtime {
namespace {
constexpr std::size_t kBuffer = 1 << 20;
constexpr std::size_t kCell = 32;  // a cell at most: 10 digits, sign, point, e-308, comma
}  // namespace

CsvWriter::CsvWriter(const std::string& path, const RecordingLayout& layout)
    : layout_(layout), path_(path), buf_(kBuffer) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(path + ": cannot create (" + std::strerror(errno) + ")");
  const std::string h = layout.header() + "\n";
  failed_ = std::fwrite(h.data(), 1, h.size(), f_) != h.size();
}

CsvWriter::~CsvWriter() {
  if (f_) std::fclose(f_);
}

void CsvWriter::flush() {
  if (used_ && std::fwrite(buf_.data(), 1, used_, f_) != used_) failed_ = true;
  used_ = 0;
}

void CsvWriter::write(const double* values) {
  const auto& cols = layout_.columns();
  if (buf_.size() - used_ < kCell * cols.size() + 1) flush();
  char* p = buf_.data() + used_;
  char* const end = buf_.data() + buf_.size();
  for (std::size_t i = 0; i < cols.size(); ++i) {
    if (i) *p++ = ',';
    const double v = values[i];
    if (cols[i].source == Column::Source::kTime) {
      p = std::to_chars(p, end, v, std::chars_format::fixed, 6).ptr;
    } else if (cols[i].format == fw::SignalFormat::kFlag) {
      p = std::to_chars(p, end, v != 0.0 ? 1 : 0).ptr;
    } else if (cols[i].format == fw::SignalFormat::kExact) {
      p = std::to_chars(p, end, v).ptr;
    } else {
      p = std::to_chars(p, end, v, std::chars_format::general, 10).ptr;
    }
  }
  *p++ = '\n';
  used_ = static_cast<std::size_t>(p - buf_.data());
}

void CsvWriter::close() {
  if (!f_) return;
  flush();
  const bool bad = failed_ || std::ferror(f_) != 0;
  const int rc = std::fclose(f_);
  f_ = nullptr;
  if (bad || rc != 0) throw std::runtime_error(path_ + ": write failed");
  std::vector<ColumnMeta> meta;
  for (const Column& c : layout_.columns()) meta.push_back({c.name, c.unit, c.doc});
  if (!write_columns_meta(path_, meta)) {
    throw std::runtime_error(meta_path_of(path_) + ": write failed");
  }
}

}  // namespace tether::runtime
