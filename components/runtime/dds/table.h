// A preallocated table of doubles, one row per tick, written to CSV after the run: the loop
// only stores numbers, it never formats or touches a file.
//
// When a backing prefix is set (ComponentApp does, per process), the rows live in a shared
// mapping of a tmpfs file, <prefix>.rows with the column names in <prefix>.cols. A process
// killed with -9 never writes its CSV, but what it stored is in that file and survives it:
// the launcher turns such leftovers back into rows (launch/table_recovery.h). A clean finish
// writes the CSV and removes them. tmpfs, not the run folder: a shared mapping of a disk
// file write-protects its pages for writeback, and the loop would fault (and may wait on the
// journal) now and then. The mapping is allocated and populated up front, so the loop never
// faults a page in and the RSS does not creep as the run goes on.
//
// A restarted process records from the tick after its predecessor's last row (first_row): it
// allocates and populates only the rows from there, before it joins. Not in the background:
// a thread of idle priority doing it during the run was starved for minutes (the process's
// RSS grew by the table long after its warm-up) and, holding the memory map lock while
// preempted, is the likely cause of the input ages of 9 ms at p99 (3 ms otherwise) in the
// hour's soak that ran so.
#pragma once

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <charconv>
#include <cstdio>
#include <string>
#include <vector>

namespace tether::dds {

// The launcher's spool folder for its components' tables (created and removed by it,
// launch/table_spool.h): <kTableSpoolRoot>/<kTableSpoolPrefix><launcher pid>.
constexpr const char* kTableSpoolRoot = "/dev/shm";
constexpr const char* kTableSpoolPrefix = "tether-tables-";
inline std::string table_spool_dir(long launcher_pid) {
  return std::string(kTableSpoolRoot) + "/" + kTableSpoolPrefix + std::to_string(launcher_pid);
}

class Table {
 public:
  // Rows of a table created after this go to <prefix>.rows (empty: plain memory).
  static std::string& backing_prefix() {
    static std::string prefix;
    return prefix;
  }

  // Rows 0 .. rows; a restarted process passes the first row it will write.
  Table(std::vector<std::string> columns, long rows, long first_row = 0)
      : columns_(std::move(columns)),
        stride_(columns_.size() + 1),
        n_(stride_ * static_cast<std::size_t>(rows + 1)) {
    if (!backing_prefix().empty()) map(backing_prefix(), std::clamp(first_row, 0L, rows));
    if (!data_) {
      heap_.assign(n_, 0.0);
      data_ = heap_.data();
    }
  }
  ~Table() {
    if (mapped_) munmap(data_, n_ * sizeof(double));
  }
  Table(const Table&) = delete;
  Table& operator=(const Table&) = delete;

  // Row k to fill, or nullptr past the end. It counts as written only once commit(k) marks
  // it: a process killed while filling leaves an unmarked row, which recovery never takes.
  double* row(long k) {
    const std::size_t at = stride_ * static_cast<std::size_t>(k);
    if (k < 0 || at + stride_ > n_) return nullptr;
    if (k + 1 > used_) used_ = k + 1;
    if (k < first_) first_ = k;
    return &data_[at];
  }
  void commit(long k) {
    const std::size_t at = stride_ * static_cast<std::size_t>(k);
    if (k < 0 || at + stride_ > n_) return;
    // The values before the mark, in program order: the compiler may not sink them past it.
    // A killed process's completed stores are in the shared page whatever the CPU buffered.
    std::atomic_signal_fence(std::memory_order_release);
    data_[at + stride_ - 1] = 1.0;  // the row was written (hidden column)
  }
  // Column c is written as the shortest text that reads back bit for bit (else 10 digits).
  // A row recovered from a killed incarnation is written at 10 digits like every other.
  void exact(std::size_t c) {
    if (c < exact_.size()) exact_[c] = 1;
  }
  void exact_all() { std::fill(exact_.begin(), exact_.end(), 1); }
  bool write_csv(const std::string& path) const {
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f) return false;
    for (std::size_t c = 0; c < columns_.size(); ++c) {
      std::fprintf(f, "%s%s", c ? "," : "", columns_[c].c_str());
    }
    std::fprintf(f, "\n");
    // std::to_chars, not fprintf: the same text as %.10g, several times faster, and an hour's
    // controller table is 90 M numbers written after the loop, within the launcher's bound.
    std::vector<char> buf(1 << 20);
    const std::size_t room = 32 * columns_.size() + 1;  // a row at most: 10 digits, sign, e-308
    std::size_t used = 0;
    bool ok = true;
    for (long k = first_; k < used_; ++k) {
      if (buf.size() - used < room) {
        ok = ok && std::fwrite(buf.data(), 1, used, f) == used;
        used = 0;
        if (buf.size() < room) buf.resize(room);
      }
      char* p = buf.data() + used;
      char* const end = buf.data() + buf.size();
      for (std::size_t c = 0; c < columns_.size(); ++c) {
        if (c) *p++ = ',';
        const double v = data_[stride_ * static_cast<std::size_t>(k) + c];
        p = exact_[c] ? std::to_chars(p, end, v).ptr
                      : std::to_chars(p, end, v, std::chars_format::general, 10).ptr;
      }
      *p++ = '\n';
      used = static_cast<std::size_t>(p - buf.data());
    }
    ok = ok && std::fwrite(buf.data(), 1, used, f) == used;
    ok = std::fclose(f) == 0 && ok;
    if (ok && mapped_) {
      unlink((file_ + ".rows").c_str());
      unlink((file_ + ".cols").c_str());
    }
    return ok;
  }

 private:
  void map(const std::string& prefix, long first_row) {
    static int count = 0;
    file_ = prefix + (count++ ? "." + std::to_string(count) : "");
    const std::size_t bytes = n_ * sizeof(double);
    const int fd = open((file_ + ".rows").c_str(), O_RDWR | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0) return;
    // Rows before first_row stay a hole: never written, read back as zeros (uncommitted).
    const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
    const std::size_t from =
        stride_ * sizeof(double) * static_cast<std::size_t>(first_row) / page * page;
    if (ftruncate(fd, static_cast<off_t>(bytes)) == 0 &&
        posix_fallocate(fd, static_cast<off_t>(from), static_cast<off_t>(bytes - from)) == 0) {
      const int populate = first_row == 0 ? MAP_POPULATE : 0;
      void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_SHARED | populate, fd, 0);
      if (p != MAP_FAILED) {
        data_ = static_cast<double*>(p);
        mapped_ = true;
        // The rows it will write, now (MAP_POPULATE would take the whole file).
        if (first_row > 0)
          madvise(reinterpret_cast<char*>(p) + from, bytes - from, MADV_POPULATE_WRITE);
      }
    }
    close(fd);
    if (!mapped_) {
      unlink((file_ + ".rows").c_str());
      return;
    }
    if (std::FILE* c = std::fopen((file_ + ".cols").c_str(), "w")) {
      for (std::size_t i = 0; i < columns_.size(); ++i) {
        std::fprintf(c, "%s%s", i ? "," : "", columns_[i].c_str());
      }
      std::fprintf(c, "\n");
      std::fclose(c);
    }
  }

  std::vector<std::string> columns_;
  std::vector<char> exact_ = std::vector<char>(columns_.size(), 0);
  std::size_t stride_;
  std::size_t n_;
  std::vector<double> heap_;
  double* data_ = nullptr;
  bool mapped_ = false;
  std::string file_;
  long used_ = 0;
  long first_ = 1L << 62;  // a restarted component records from the tick it joined at
};

}  // namespace tether::dds
