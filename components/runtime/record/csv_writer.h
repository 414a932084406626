// recording.csv: a header row, then one row per tick in the layout's columns, SI units
// (s, m, m/s, N). t with six decimals, flags as 0/1, every other value with 10 significant
// digits (std::to_chars: the text of printf's %.10g, several times faster).
//
// The text is formatted and written on a thread of the writer's own: the simulator only
// copies each row into a block, so a recorded run costs about what an unrecorded one does
// when a second core is free. Blocks are preallocated and few; a producer faster than the
// formatting waits for a free one (memory stays bounded, no row is dropped).
#pragma once

#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "runtime/record/layout.h"

namespace tether::runtime {

class CsvWriter {
 public:
  CsvWriter(const std::string& path, const RecordingLayout& layout);  // throws runtime_error
  ~CsvWriter();
  CsvWriter(const CsvWriter&) = delete;
  CsvWriter& operator=(const CsvWriter&) = delete;
  // Allocation-free; waits only while every block is full. Throws std::logic_error after
  // close().
  void write(const double* values);
  void close();  // throws when the data did not reach the file

 private:
  struct Block {
    std::vector<double> values;  // rows × columns
    std::size_t rows = 0;
  };
  void hand_over();                       // the block being filled, to the formatting thread
  void format_loop();                     // the formatting thread
  void format_block(const Block& block);  // to text, to the file
  void format_row(const double* values);
  void flush();
  void stop();

  const RecordingLayout& layout_;
  const std::size_t columns_;
  std::FILE* f_ = nullptr;
  std::string path_;
  std::vector<char> buf_;  // the formatting thread's
  std::size_t used_ = 0;
  bool failed_ = false;  // written by the formatting thread, read after it joined

  std::vector<Block> blocks_;
  std::size_t filling_ = 0;  // the producer's block
  std::size_t next_ = 0;     // the next block to format
  std::size_t pending_ = 0;  // blocks handed over and not yet written
  bool closing_ = false;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::thread thread_;
};

}  // namespace tether::runtime
