#include "model/expression.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string_view>
#include <system_error>
#include <utility>

namespace tether::model {

namespace {

enum class TokenKind {
  kNumber,
  kIdentifier,
  kPlus,
  kMinus,
  kStar,
  kSlash,
  kCaret,
  kLeftParen,
  kRightParen,
  kComma,
  kEnd,
};

struct Token {
  TokenKind kind;
  std::string_view text;
  std::size_t column;  // 1-based
  double number;       // only for kNumber
};

// Recursion in the parser is bounded separately from the evaluation stack: "-(-(-(...t)))"
// needs one stack entry but one C++ frame per level.
constexpr int kMaxNesting = 200;

// M_PI and M_E are POSIX, not ISO C++.
constexpr double kPi = 3.141592653589793238462643383279502884;
constexpr double kE = 2.718281828459045235360287471352662498;

[[noreturn]] void fail(std::size_t column, const std::string& what) {
  throw ExpressionError("column " + std::to_string(column) + ": " + what);
}

std::string quote(const Token& token) {
  if (token.kind == TokenKind::kEnd) return "end of input";
  return "'" + std::string(token.text) + "'";
}

std::string printable(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (byte >= 0x20 && byte < 0x7f) return std::string(1, c);
  static constexpr char kHex[] = "0123456789abcdef";
  return std::string("\\x") + kHex[byte >> 4] + kHex[byte & 0xf];
}

constexpr std::string_view kOperatorChars = "+-*/^(),";
constexpr TokenKind kOperatorKinds[] = {
    TokenKind::kPlus,  TokenKind::kMinus,     TokenKind::kStar,       TokenKind::kSlash,
    TokenKind::kCaret, TokenKind::kLeftParen, TokenKind::kRightParen, TokenKind::kComma,
};
static_assert(sizeof(kOperatorKinds) / sizeof(kOperatorKinds[0]) == kOperatorChars.size());

bool is_digit(char c) {
  return c >= '0' && c <= '9';
}
bool is_identifier_start(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
}
bool is_identifier_char(char c) {
  return is_identifier_start(c) || is_digit(c);
}

std::vector<Token> tokenize(std::string_view text) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    const std::size_t column = i + 1;
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++i;
      continue;
    }
    if (is_digit(c) || (c == '.' && i + 1 < text.size() && is_digit(text[i + 1]))) {
      const std::size_t start = i;
      while (i < text.size() && is_digit(text[i])) ++i;
      if (i < text.size() && text[i] == '.') {
        ++i;
        while (i < text.size() && is_digit(text[i])) ++i;
      }
      // Only swallow 'e' when an exponent really follows, so "2e" is a number then the
      // constant e (reported as trailing garbage) rather than a malformed number.
      if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        std::size_t j = i + 1;
        if (j < text.size() && (text[j] == '+' || text[j] == '-')) ++j;
        if (j < text.size() && is_digit(text[j])) {
          i = j;
          while (i < text.size() && is_digit(text[i])) ++i;
        }
      }
      const std::string_view literal = text.substr(start, i - start);
      double value = 0.0;
      // from_chars, unlike strtod, ignores the global locale's decimal separator.
      const auto [end, ec] =
          std::from_chars(literal.data(), literal.data() + literal.size(), value);
      if (ec != std::errc() || end != literal.data() + literal.size()) {
        fail(column, "number out of range '" + std::string(literal) + "'");
      }
      tokens.push_back({TokenKind::kNumber, literal, column, value});
      continue;
    }
    if (is_identifier_start(c)) {
      const std::size_t start = i;
      while (i < text.size() && is_identifier_char(text[i])) ++i;
      tokens.push_back({TokenKind::kIdentifier, text.substr(start, i - start), column, 0.0});
      continue;
    }
    const std::size_t op = kOperatorChars.find(c);
    if (op == std::string_view::npos) {
      fail(column, "unexpected character '" + printable(c) + "'");
    }
    const TokenKind kind = kOperatorKinds[op];
    tokens.push_back({kind, text.substr(i, 1), column, 0.0});
    ++i;
  }
  tokens.push_back({TokenKind::kEnd, std::string_view(), text.size() + 1, 0.0});
  return tokens;
}

double sign(double x) {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

// The inner rate is tested first so that a t-independent argument yields rate 0 even where
// the outer derivative is infinite or NaN.
double chain(double inner_rate, double outer_derivative) {
  return inner_rate == 0.0 ? 0.0 : inner_rate * outer_derivative;
}

}  // namespace

class Expression::Compiler {
 public:
  explicit Compiler(std::string_view text) : tokens_(tokenize(text)) {}

  std::vector<Instruction> run() {
    if (peek().kind == TokenKind::kEnd) fail(peek().column, "empty expression");
    parse_sum();
    const Token& rest = peek();
    if (rest.kind == TokenKind::kRightParen) fail(rest.column, "unbalanced ')'");
    if (rest.kind != TokenKind::kEnd) {
      fail(rest.column, "unexpected " + quote(rest) + " after a complete expression");
    }
    return std::move(program_);
  }

 private:
  struct Function {
    std::string_view name;
    Op op;
    int arity;
  };
  static constexpr std::array<Function, 11> kFunctions{{
      {"sin", Op::kSin, 1},
      {"cos", Op::kCos, 1},
      {"tan", Op::kTan, 1},
      {"exp", Op::kExp, 1},
      {"log", Op::kLog, 1},
      {"sqrt", Op::kSqrt, 1},
      {"abs", Op::kAbs, 1},
      {"tanh", Op::kTanh, 1},
      {"min", Op::kMin, 2},
      {"max", Op::kMax, 2},
      {"pow", Op::kPow, 2},
  }};

  // RAII so every exit from a nested parse, including a throw, restores the count.
  class NestingGuard {
   public:
    NestingGuard(Compiler& compiler, const Token& where) : compiler_(compiler) {
      if (++compiler_.nesting_ > kMaxNesting) fail(where.column, "expression nested too deeply");
    }
    ~NestingGuard() { --compiler_.nesting_; }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;

   private:
    Compiler& compiler_;
  };

  const Token& peek() const { return tokens_[position_]; }
  const Token& next() { return tokens_[position_++]; }
  bool at(TokenKind kind) const { return peek().kind == kind; }

  void emit(Op op, const Token& source, double constant = 0.0) {
    switch (op) {
      case Op::kConstant:
      case Op::kT:
        if (++depth_ > kMaxStackDepth) {
          fail(source.column, "expression needs more than " + std::to_string(kMaxStackDepth) +
                                  " stack entries at " + quote(source));
        }
        break;
      case Op::kAdd:
      case Op::kSubtract:
      case Op::kMultiply:
      case Op::kDivide:
      case Op::kPow:
      case Op::kMin:
      case Op::kMax:
        --depth_;
        break;
      default:
        break;
    }
    program_.push_back({op, constant});
  }

  void parse_sum() {
    parse_product();
    while (at(TokenKind::kPlus) || at(TokenKind::kMinus)) {
      const Token& op = next();
      parse_product();
      emit(op.kind == TokenKind::kPlus ? Op::kAdd : Op::kSubtract, op);
    }
  }

  void parse_product() {
    parse_unary();
    while (at(TokenKind::kStar) || at(TokenKind::kSlash)) {
      const Token& op = next();
      parse_unary();
      emit(op.kind == TokenKind::kStar ? Op::kMultiply : Op::kDivide, op);
    }
  }

  void parse_unary() {
    const NestingGuard guard(*this, peek());
    if (at(TokenKind::kMinus) || at(TokenKind::kPlus)) {
      const Token& op = next();
      parse_unary();
      if (op.kind == TokenKind::kMinus) emit(Op::kNegate, op);
      return;
    }
    parse_power();
  }

  void parse_power() {
    parse_primary();
    if (at(TokenKind::kCaret)) {
      const Token& op = next();
      // Recursing through unary (not primary) makes ^ right-associative and allows 2^-t.
      parse_unary();
      emit(Op::kPow, op);
    }
  }

  void expect_closing(const Token& open) {
    if (!at(TokenKind::kRightParen)) {
      fail(peek().column, "expected ')' to close '(' at column " + std::to_string(open.column) +
                              ", got " + quote(peek()));
    }
    next();
    --open_parens_;
  }

  void parse_primary() {
    const Token& token = next();
    switch (token.kind) {
      case TokenKind::kNumber:
        emit(Op::kConstant, token, token.number);
        return;
      case TokenKind::kIdentifier:
        parse_identifier(token);
        return;
      case TokenKind::kLeftParen:
        ++open_parens_;
        parse_sum();
        expect_closing(token);
        return;
      case TokenKind::kRightParen:
        if (open_parens_ == 0) fail(token.column, "unbalanced ')'");
        break;
      default:
        break;
    }
    fail(token.column, "expected an operand, got " + quote(token));
  }

  void parse_identifier(const Token& name) {
    if (name.text == "t") return emit(Op::kT, name);
    if (name.text == "pi") return emit(Op::kConstant, name, kPi);
    if (name.text == "e") return emit(Op::kConstant, name, kE);
    const Function* function = nullptr;
    for (const Function& candidate : kFunctions) {
      if (candidate.name == name.text) function = &candidate;
    }
    if (function == nullptr) {
      fail(name.column,
           std::string(at(TokenKind::kLeftParen) ? "unknown function " : "unknown identifier ") +
               quote(name));
    }
    if (!at(TokenKind::kLeftParen)) {
      fail(peek().column, "expected '(' after function " + quote(name) + ", got " + quote(peek()));
    }
    const Token& open = next();
    ++open_parens_;
    int arguments = 0;
    if (!at(TokenKind::kRightParen)) {
      parse_sum();
      ++arguments;
      while (at(TokenKind::kComma)) {
        next();
        parse_sum();
        ++arguments;
      }
    }
    expect_closing(open);
    if (arguments != function->arity) {
      fail(name.column, "function " + quote(name) + " takes " + std::to_string(function->arity) +
                            (function->arity == 1 ? " argument" : " arguments") + ", got " +
                            std::to_string(arguments));
    }
    emit(function->op, name);
  }

  std::vector<Token> tokens_;
  std::size_t position_ = 0;
  std::vector<Instruction> program_;
  std::size_t depth_ = 0;
  int nesting_ = 0;
  int open_parens_ = 0;
};

Expression Expression::compile(const std::string& text) {
  return Expression(text, Compiler(text).run());
}

ValueAndRate Expression::evaluate(double t) const noexcept {
  std::array<ValueAndRate, kMaxStackDepth> stack;
  std::size_t top = 0;  // number of live entries
  for (const Instruction& instruction : program_) {
    if (instruction.op == Op::kConstant) {
      stack[top++] = {instruction.constant, 0.0};
      continue;
    }
    if (instruction.op == Op::kT) {
      stack[top++] = {t, 1.0};
      continue;
    }
    ValueAndRate& a = stack[top - 1];
    const double v = a.value;
    const double r = a.rate;
    switch (instruction.op) {
      case Op::kNegate:
        a = {-v, -r};
        continue;
      case Op::kSin:
        a = {std::sin(v), chain(r, std::cos(v))};
        continue;
      case Op::kCos:
        a = {std::cos(v), chain(r, -std::sin(v))};
        continue;
      case Op::kTan: {
        const double tan_v = std::tan(v);
        a = {tan_v, chain(r, 1.0 + tan_v * tan_v)};
        continue;
      }
      case Op::kExp: {
        const double exp_v = std::exp(v);
        a = {exp_v, chain(r, exp_v)};
        continue;
      }
      case Op::kLog:
        a = {std::log(v), chain(r, 1.0 / v)};
        continue;
      case Op::kSqrt: {
        const double sqrt_v = std::sqrt(v);
        a = {sqrt_v, chain(r, 0.5 / sqrt_v)};
        continue;
      }
      case Op::kAbs:
        a = {std::fabs(v), chain(r, sign(v))};
        continue;
      case Op::kTanh: {
        const double tanh_v = std::tanh(v);
        a = {tanh_v, chain(r, 1.0 - tanh_v * tanh_v)};
        continue;
      }
      default:
        break;
    }
    // Binary: the left operand sits below the right one and receives the result.
    const ValueAndRate b = stack[--top];
    ValueAndRate& left = stack[top - 1];
    const double u = left.value;
    const double s = left.rate;
    switch (instruction.op) {
      case Op::kAdd:
        left = {u + b.value, s + b.rate};
        break;
      case Op::kSubtract:
        left = {u - b.value, s - b.rate};
        break;
      case Op::kMultiply:
        left = {u * b.value, s * b.value + u * b.rate};
        break;
      case Op::kDivide:
        left = {u / b.value, (s * b.value - u * b.rate) / (b.value * b.value)};
        break;
      case Op::kPow: {
        // d(u^w) = w u^(w-1) du + ln(u) u^w dw. Dropping the dw term when dw == 0 keeps the
        // power rule valid for u <= 0 (e.g. t^2 at negative t), where ln(u) is undefined.
        const double value = std::pow(u, b.value);
        const double from_base = chain(s, b.value * std::pow(u, b.value - 1.0));
        const double from_exponent = chain(b.rate, std::log(u) * value);
        left = {value, from_base + from_exponent};
        break;
      }
      case Op::kMin:
        if (b.value < u) left = b;
        break;
      case Op::kMax:
        if (b.value > u) left = b;
        break;
      default:
        break;
    }
  }
  return stack[0];
}

}  // namespace tether::model
