// libFuzzer harness: the round-trip trace reader (a CSV of measured delays). A bad trace is a
// std::runtime_error naming the file and line; anything else is a defect.
#include <cstddef>
#include <cstdint>
#include <cstdio>

#include <stdexcept>
#include "fuzz_input.h"
#include "runtime/config/rtt_trace_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = tether::fuzz::as_file(data, size, "trace.csv");
  try {
    tether::runtime::load_rtt_trace_ms(path);
  } catch (const std::runtime_error&) {
  }
  std::remove(path.c_str());
  return 0;
}
