// A user-written formula in one variable t (e.g. a delay profile in a scenario file).
// Parsing happens once at configuration time; evaluation runs inside the 1 kHz loop, so it
// walks a flat program over a fixed-size stack and never touches the heap. Values carry
// their derivative (forward-mode dual numbers) because the controller needs d tau/dt too,
// and differentiating by finite differences would cost accuracy near the rate limit.
//
// Grammar, loosest binding first:
//   sum     := product (('+' | '-') product)*
//   product := unary (('*' | '/') unary)*
//   unary   := ('-' | '+') unary | power
//   power   := primary ('^' unary)?          right-associative; binds tighter than unary minus
//   primary := number | 't' | 'pi' | 'e' | function '(' sum (',' sum)* ')' | '(' sum ')'
// Functions: sin cos tan exp log sqrt abs tanh (one argument), min max pow (two).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace tether::model {

struct ValueAndRate {
  double value;  // f(t)
  double rate;   // df/dt
};

// The message always starts with "column N: " (1-based, in bytes) so a scenario loader can
// point at the offending character of the line it read.
struct ExpressionError : std::invalid_argument {
  using std::invalid_argument::invalid_argument;
};

class Expression {
 public:
  // Deeper programs are rejected at compile time so evaluate() can use a fixed array.
  static constexpr std::size_t kMaxStackDepth = 64;

  // Throws ExpressionError naming the column and the offending token, e.g.
  // "column 7: unknown function 'cso'".
  static Expression compile(const std::string& text);

  // Never allocates. Outside a function's domain the result follows IEEE arithmetic (NaN or
  // inf) rather than failing, so callers validate with sample_extremes() at configuration time.
  // A sub-expression that does not depend on t has rate exactly 0, even where the chain rule
  // would multiply 0 by an infinite derivative (e.g. sqrt(0)).
  ValueAndRate evaluate(double t) const noexcept;

  const std::string& text() const { return text_; }

 private:
  enum class Op : unsigned char {
    kConstant,
    kT,
    kNegate,
    kAdd,
    kSubtract,
    kMultiply,
    kDivide,
    kPow,
    kMin,
    kMax,
    kSin,
    kCos,
    kTan,
    kExp,
    kLog,
    kSqrt,
    kAbs,
    kTanh,
  };
  struct Instruction {
    Op op;
    double constant;  // only for kConstant
  };
  class Compiler;

  Expression(std::string text, std::vector<Instruction> program)
      : text_(std::move(text)), program_(std::move(program)) {}

  std::string text_;
  std::vector<Instruction> program_;  // postfix order; leaves exactly one entry on the stack
};

}  // namespace tether::model
