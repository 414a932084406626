#include "runtime/record/csv_writer.h"

#include "runtime/record/columns_meta.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

namespace tether::runtime {
namespace {
constexpr std::size_t kBuffer = 1 << 20;
constexpr std::size_t kCell = 32;  // a cell at most: 10 digits, sign, point, e-308, comma
// Four blocks of 512 rows: half a megabyte for the paper's 32 columns, and 512 ticks of slack
// between the simulator and the formatting before either waits for the other.
constexpr std::size_t kBlocks = 4;
constexpr std::size_t kRowsPerBlock = 512;
}  // namespace

CsvWriter::CsvWriter(const std::string& path, const RecordingLayout& layout)
    : layout_(layout), columns_(layout.columns().size()), path_(path), buf_(kBuffer) {
  f_ = std::fopen(path.c_str(), "w");
  if (!f_) throw std::runtime_error(path + ": cannot create (" + std::strerror(errno) + ")");
  try {
    const std::string h = layout.header() + "\n";
    failed_ = std::fwrite(h.data(), 1, h.size(), f_) != h.size();
    blocks_.resize(kBlocks);
    for (Block& b : blocks_) b.values.resize(kRowsPerBlock * columns_);
    thread_ = std::thread([this] { format_loop(); });
  } catch (...) {
    std::fclose(f_);  // no destructor runs for a constructor that throws
    throw;
  }
}

// Without close() (a run unwinding): what was written still reaches the file.
CsvWriter::~CsvWriter() {
  stop();
  if (!f_) return;
  flush();
  std::fclose(f_);
}

void CsvWriter::write(const double* values) {
  // After close() nothing formats what is written: a row would be lost, then write() would
  // wait for a free block forever.
  if (!f_) throw std::logic_error(path_ + ": row written after close()");
  Block& b = blocks_[filling_];
  std::copy(values, values + columns_, b.values.data() + b.rows * columns_);
  if (++b.rows == kRowsPerBlock) hand_over();
}

void CsvWriter::hand_over() {
  std::unique_lock<std::mutex> lock(mutex_);
  ++pending_;
  changed_.notify_all();
  filling_ = (filling_ + 1) % kBlocks;
  // The next block is free once fewer than all of them wait to be written.
  changed_.wait(lock, [this] { return pending_ < kBlocks; });
  blocks_[filling_].rows = 0;
}

void CsvWriter::format_loop() {
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [this] { return pending_ > 0 || closing_; });
    if (pending_ == 0) return;  // closing, and everything handed over is written
    const Block& b = blocks_[next_];
    lock.unlock();
    format_block(b);
    lock.lock();
    next_ = (next_ + 1) % kBlocks;
    --pending_;
    changed_.notify_all();
  }
}

void CsvWriter::format_block(const Block& block) {
  for (std::size_t r = 0; r < block.rows; ++r) format_row(block.values.data() + r * columns_);
}

void CsvWriter::flush() {
  if (used_ && std::fwrite(buf_.data(), 1, used_, f_) != used_) failed_ = true;
  used_ = 0;
}

void CsvWriter::format_row(const double* values) {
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

// Hands over what is left and waits until the formatting thread has written it.
void CsvWriter::stop() {
  if (!thread_.joinable()) return;
  {
    std::unique_lock<std::mutex> lock(mutex_);
    if (blocks_[filling_].rows > 0) ++pending_;
    closing_ = true;
    changed_.notify_all();
  }
  thread_.join();
}

void CsvWriter::close() {
  if (!f_) return;
  stop();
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
