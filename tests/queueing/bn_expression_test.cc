// b_n written as an expression in n: values, precedence, functions, and the located refusals.
#include "engine/queueing/bn_expression.h"

#include <gtest/gtest.h>

namespace flotilla::queueing {
namespace {

TEST(BnExpression, TabulatesTheExpressionOverN) {
  std::string e;
  const auto b = tabulate_bn_expression("1/(n+1)", 4, &e);
  ASSERT_TRUE(b.has_value()) << e;
  EXPECT_EQ(*b, (std::vector<double>{1.0, 0.5, 1.0 / 3.0, 0.25}));
  const auto p = tabulate_bn_expression(" min(1, 2 ^ -n * 3) - 0*exp(n) ", 3, &e);
  ASSERT_TRUE(p.has_value()) << e;
  EXPECT_EQ(*p, (std::vector<double>{1.0, 1.0, 0.75}));
  const auto q = tabulate_bn_expression("max(0, 1 - n/4)", 6, &e);
  ASSERT_TRUE(q.has_value()) << e;
  EXPECT_DOUBLE_EQ((*q)[2], 0.5);
  EXPECT_DOUBLE_EQ((*q)[5], 0.0);
  // Precedence: * before +, ^ right-associative.
  EXPECT_DOUBLE_EQ(tabulate_bn_expression("0.1 + 0.2*2", 1, &e)->front(), 0.5);
  EXPECT_DOUBLE_EQ(tabulate_bn_expression("0.5^2^1", 1, &e)->front(), 0.25);
}

TEST(BnExpression, RefusesBadTextWithItsColumnAndValuesOutsideZeroOne) {
  std::string e;
  EXPECT_FALSE(tabulate_bn_expression("1/(n+", 3, &e).has_value());
  EXPECT_EQ(e, "at column 6: expected a number, n, a function or '('");
  EXPECT_FALSE(tabulate_bn_expression("1/(k+1)", 3, &e).has_value());
  EXPECT_EQ(e, "at column 5: unknown name 'k' (n, exp, min, max)");
  EXPECT_FALSE(tabulate_bn_expression("1/(n+1))", 3, &e).has_value());
  EXPECT_EQ(e, "at column 8: unexpected ')'");
  EXPECT_FALSE(tabulate_bn_expression("n/2", 4, &e).has_value());
  EXPECT_EQ(e, "gives 1.5 at n = 3, not a probability in [0, 1]");
  EXPECT_FALSE(tabulate_bn_expression("1/n", 2, &e).has_value());
  EXPECT_EQ(e, "gives inf at n = 0, not a probability in [0, 1]");
}

}  // namespace
}  // namespace flotilla::queueing
