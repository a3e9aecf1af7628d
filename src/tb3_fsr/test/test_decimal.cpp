// parseDecimal: the CLIs' one number parser (plan, localize_bag, rasterize_world).
#include <gtest/gtest.h>

#include "tb3_fsr/common/decimal.h"

using tb3_fsr::parseDecimal;

TEST(Decimal, PlainDecimalsAreRead) {
  double v = 0.0;
  EXPECT_EQ(parseDecimal("0.05", v), "");
  EXPECT_DOUBLE_EQ(v, 0.05);
  EXPECT_EQ(parseDecimal("-6.5", v), "");
  EXPECT_DOUBLE_EQ(v, -6.5);
  EXPECT_EQ(parseDecimal("+1e-3", v), "");
  EXPECT_DOUBLE_EQ(v, 1e-3);
  EXPECT_EQ(parseDecimal(".5", v), "");
  EXPECT_DOUBLE_EQ(v, 0.5);
  EXPECT_EQ(parseDecimal("7.", v), "");
  EXPECT_DOUBLE_EQ(v, 7.0);
  EXPECT_EQ(parseDecimal("1e-400", v), "");  // underflow to (nearly) zero is a number
  EXPECT_NEAR(v, 0.0, 1e-300);
}

TEST(Decimal, WhatStrtodWouldTakeIsRefusedWithTheText) {
  for (const char* bad : {"0x10", "inf", "-inf", "nan", "1.5.2", "", "--", "1e", "e5", " 1", "1 ", "1,5"}) {
    double v = 42.0;
    const std::string why = parseDecimal(bad, v);
    EXPECT_EQ(why, "not a decimal number: '" + std::string(bad) + "'") << bad;
    EXPECT_EQ(v, 42.0) << bad;  // untouched
  }
  double v = 0.0;
  EXPECT_EQ(parseDecimal("1e999", v), "out of range: '1e999'");
  EXPECT_EQ(parseDecimal("-1e999", v), "out of range: '-1e999'");
}
