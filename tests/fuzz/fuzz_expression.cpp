// libFuzzer harness: the delay-profile expression compiler, and the compiled program run over
// a second. A bad expression is an ExpressionError naming the column; a good one evaluates
// without allocating, to any value IEEE arithmetic gives (NaN included).
#include <cstddef>
#include <cstdint>
#include <string>

#include "model/expression.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tether::model::Expression e = tether::model::Expression::compile(text);
    volatile double sink = 0.0;
    for (int k = 0; k <= 100; ++k) sink = sink + e.evaluate(0.01 * k).value;
  } catch (const tether::model::ExpressionError&) {
  }
  return 0;
}
