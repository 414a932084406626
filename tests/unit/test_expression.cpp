#include "model/expression.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

namespace tether::model {
namespace {

constexpr double kPi = 3.141592653589793238462643383279502884;

// Message of the ExpressionError thrown by compile(text), or "" when it compiles.
std::string compile_error(const std::string& text) {
  try {
    Expression::compile(text);
  } catch (const ExpressionError& error) {
    return error.what();
  }
  return "";
}

double value_at(const std::string& text, double t) {
  return Expression::compile(text).evaluate(t).value;
}

TEST(Expression, PaperCosineMatchesClosedFormValueAndDerivative) {
  const Expression e = Expression::compile("0.1-0.1*cos(pi*t/10)");
  for (double t : {0.0, 0.37, 2.5, 5.0, 10.0, 13.1, 19.99}) {
    const ValueAndRate r = e.evaluate(t);
    EXPECT_NEAR(r.value, 0.1 - 0.1 * std::cos(kPi * t / 10), 1e-15) << "t=" << t;
    EXPECT_NEAR(r.rate, 0.01 * kPi * std::sin(kPi * t / 10), 1e-15) << "t=" << t;
  }
}

TEST(Expression, KeepsSourceText) {
  EXPECT_EQ(Expression::compile(" 2*t ").text(), " 2*t ");
}

TEST(Expression, ParsesNumberForms) {
  EXPECT_DOUBLE_EQ(value_at("1e-3", 0), 1e-3);
  EXPECT_DOUBLE_EQ(value_at(".5", 0), 0.5);
  EXPECT_DOUBLE_EQ(value_at("5.", 0), 5.0);
  EXPECT_DOUBLE_EQ(value_at("2.5E+2", 0), 250.0);
  EXPECT_DOUBLE_EQ(value_at("pi", 0), kPi);
  EXPECT_DOUBLE_EQ(value_at("e", 0), std::exp(1.0));
}

TEST(Expression, ConstantHasZeroRateAndVariableHasUnitRate) {
  EXPECT_EQ(Expression::compile("3").evaluate(7).rate, 0.0);
  const ValueAndRate r = Expression::compile("t").evaluate(7);
  EXPECT_EQ(r.value, 7.0);
  EXPECT_EQ(r.rate, 1.0);
}

TEST(Expression, MultiplicationBindsTighterThanAddition) {
  EXPECT_DOUBLE_EQ(value_at("1+2*3", 0), 7.0);
  EXPECT_DOUBLE_EQ(value_at("(1+2)*3", 0), 9.0);
  EXPECT_DOUBLE_EQ(value_at("8-2-1", 0), 5.0);
  EXPECT_DOUBLE_EQ(value_at("8/2/2", 0), 2.0);
}

TEST(Expression, PowerIsRightAssociative) {
  EXPECT_DOUBLE_EQ(value_at("2^3^2", 0), 512.0);
}

TEST(Expression, PowerBindsTighterThanUnaryMinus) {
  EXPECT_DOUBLE_EQ(value_at("-t^2", 3), -9.0);
  EXPECT_DOUBLE_EQ(value_at("(-t)^2", 3), 9.0);
  EXPECT_DOUBLE_EQ(value_at("2^-1", 0), 0.5);
  EXPECT_DOUBLE_EQ(value_at("-2*-3", 0), 6.0);
  EXPECT_DOUBLE_EQ(value_at("+t - -t", 2), 4.0);
}

TEST(Expression, FunctionsMatchClosedFormDerivatives) {
  struct Case {
    const char* text;
    double (*f)(double);
    double (*df)(double);
  };
  const Case cases[] = {
      {"sin(2*t)", [](double t) { return std::sin(2 * t); },
       [](double t) { return 2 * std::cos(2 * t); }},
      {"cos(t^2)", [](double t) { return std::cos(t * t); },
       [](double t) { return -2 * t * std::sin(t * t); }},
      {"tan(t)", [](double t) { return std::tan(t); },
       [](double t) { return 1 / (std::cos(t) * std::cos(t)); }},
      {"exp(-t/2)", [](double t) { return std::exp(-t / 2); },
       [](double t) { return -0.5 * std::exp(-t / 2); }},
      {"log(1+t)", [](double t) { return std::log(1 + t); }, [](double t) { return 1 / (1 + t); }},
      {"sqrt(t+1)", [](double t) { return std::sqrt(t + 1); },
       [](double t) { return 0.5 / std::sqrt(t + 1); }},
      {"tanh(3*t)", [](double t) { return std::tanh(3 * t); },
       [](double t) { return 3 / (std::cosh(3 * t) * std::cosh(3 * t)); }},
      {"t/(1+t^2)", [](double t) { return t / (1 + t * t); },
       [](double t) { return (1 - t * t) / ((1 + t * t) * (1 + t * t)); }},
      {"pow(t,t)", [](double t) { return std::pow(t, t); },
       [](double t) { return std::pow(t, t) * (std::log(t) + 1); }},
      {"2^t", [](double t) { return std::pow(2.0, t); },
       [](double t) { return std::log(2.0) * std::pow(2.0, t); }},
  };
  for (const Case& c : cases) {
    const Expression e = Expression::compile(c.text);
    for (double t : {0.1, 0.5, 1.3}) {
      const ValueAndRate r = e.evaluate(t);
      EXPECT_NEAR(r.value, c.f(t), 1e-12) << c.text << " at t=" << t;
      EXPECT_NEAR(r.rate, c.df(t), 1e-12) << c.text << " at t=" << t;
    }
  }
}

TEST(Expression, AbsDerivativeIsSign) {
  const Expression e = Expression::compile("abs(t-1)");
  EXPECT_EQ(e.evaluate(0.5).value, 0.5);
  EXPECT_EQ(e.evaluate(0.5).rate, -1.0);
  EXPECT_EQ(e.evaluate(2).rate, 1.0);
  EXPECT_EQ(e.evaluate(1).rate, 0.0);
}

TEST(Expression, MinAndMaxTakeTheDerivativeOfTheChosenBranch) {
  const Expression lo = Expression::compile("min(2*t, 1)");
  EXPECT_EQ(lo.evaluate(0.25).value, 0.5);
  EXPECT_EQ(lo.evaluate(0.25).rate, 2.0);
  EXPECT_EQ(lo.evaluate(3).value, 1.0);
  EXPECT_EQ(lo.evaluate(3).rate, 0.0);
  const Expression hi = Expression::compile("max(2*t, 1)");
  EXPECT_EQ(hi.evaluate(0.25).rate, 0.0);
  EXPECT_EQ(hi.evaluate(3).value, 6.0);
  EXPECT_EQ(hi.evaluate(3).rate, 2.0);
}

TEST(Expression, PowerWithConstantExponentIsDifferentiableAtNonPositiveBase) {
  const ValueAndRate square = Expression::compile("t^2").evaluate(-3);
  EXPECT_EQ(square.value, 9.0);
  EXPECT_EQ(square.rate, -6.0);
  const ValueAndRate cube = Expression::compile("pow(t, 3)").evaluate(0);
  EXPECT_EQ(cube.value, 0.0);
  EXPECT_EQ(cube.rate, 0.0);
}

TEST(Expression, ConstantSubexpressionHasZeroRateAtSingularity) {
  const ValueAndRate r = Expression::compile("t + sqrt(0)").evaluate(1);
  EXPECT_EQ(r.value, 1.0);
  EXPECT_EQ(r.rate, 1.0);
}

TEST(Expression, AcceptsDeepButBoundedStack) {
  // Right-nested sums keep every left operand on the stack until the innermost one.
  std::string text;
  for (std::size_t i = 1; i < Expression::kMaxStackDepth; ++i) text += "t+(";
  text += "t";
  text += std::string(Expression::kMaxStackDepth - 1, ')');
  const ValueAndRate r = Expression::compile(text).evaluate(2);
  EXPECT_DOUBLE_EQ(r.value, 2.0 * Expression::kMaxStackDepth);
  EXPECT_DOUBLE_EQ(r.rate, static_cast<double>(Expression::kMaxStackDepth));
}

TEST(Expression, RejectsExpressionNeedingTooDeepAStack) {
  std::string text;
  for (std::size_t i = 0; i < Expression::kMaxStackDepth; ++i) text += "t+(";
  text += "t";
  text += std::string(Expression::kMaxStackDepth, ')');
  const std::string message = compile_error(text);
  EXPECT_NE(message.find("column " + std::to_string(3 * Expression::kMaxStackDepth + 1) + ":"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("stack"), std::string::npos) << message;
}

TEST(Expression, RejectsAbsurdNestingWithoutOverflowingTheCallStack) {
  const std::string text = std::string(100000, '-') + "t";
  EXPECT_NE(compile_error(text).find("nested too deeply"), std::string::npos);
}

TEST(Expression, ErrorIsAnInvalidArgument) {
  EXPECT_THROW(Expression::compile("t +"), std::invalid_argument);
}

TEST(Expression, RejectsEmptyText) {
  EXPECT_EQ(compile_error(""), "column 1: empty expression");
  EXPECT_EQ(compile_error("   "), "column 4: empty expression");
}

TEST(Expression, RejectsUnknownFunctionNamingColumn) {
  EXPECT_EQ(compile_error("0.1 - cso(t)"), "column 7: unknown function 'cso'");
}

TEST(Expression, RejectsUnknownIdentifierNamingColumn) {
  EXPECT_EQ(compile_error("2*x"), "column 3: unknown identifier 'x'");
  EXPECT_EQ(compile_error("T"), "column 1: unknown identifier 'T'");
}

TEST(Expression, RejectsFunctionNameWithoutArguments) {
  EXPECT_EQ(compile_error("sin t"), "column 5: expected '(' after function 'sin', got 't'");
}

TEST(Expression, RejectsUnclosedParenthesis) {
  EXPECT_EQ(compile_error("(t+1"),
            "column 5: expected ')' to close '(' at column 1, got end of input");
  EXPECT_EQ(compile_error("sin(t"),
            "column 6: expected ')' to close '(' at column 4, got end of input");
}

TEST(Expression, RejectsUnopenedParenthesis) {
  EXPECT_EQ(compile_error("t+1)"), "column 4: unbalanced ')'");
  EXPECT_EQ(compile_error(")"), "column 1: unbalanced ')'");
}

TEST(Expression, RejectsTrailingGarbage) {
  EXPECT_EQ(compile_error("t 2"), "column 3: unexpected '2' after a complete expression");
  EXPECT_EQ(compile_error("2t"), "column 2: unexpected 't' after a complete expression");
  EXPECT_EQ(compile_error("1,2"), "column 2: unexpected ',' after a complete expression");
}

TEST(Expression, RejectsMissingOperand) {
  EXPECT_EQ(compile_error("t+"), "column 3: expected an operand, got end of input");
  EXPECT_EQ(compile_error("t*/2"), "column 3: expected an operand, got '/'");
  EXPECT_EQ(compile_error("(t+)"), "column 4: expected an operand, got ')'");
}

TEST(Expression, RejectsUnexpectedCharacter) {
  EXPECT_EQ(compile_error("t $ 2"), "column 3: unexpected character '$'");
}

TEST(Expression, RejectsWrongArgumentCount) {
  EXPECT_EQ(compile_error("min(t)"), "column 1: function 'min' takes 2 arguments, got 1");
  EXPECT_EQ(compile_error("1+sin(t, 2)"), "column 3: function 'sin' takes 1 argument, got 2");
  EXPECT_EQ(compile_error("pow()"), "column 1: function 'pow' takes 2 arguments, got 0");
}

TEST(Expression, RejectsOutOfRangeNumber) {
  EXPECT_EQ(compile_error("t+1e999"), "column 3: number out of range '1e999'");
}

}  // namespace
}  // namespace tether::model
