#include "core/parse.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"

namespace ts {
namespace {

TEST(Parse, NumbersAreStrict) {
  EXPECT_DOUBLE_EQ(parse_double(" 1.5 ", "s", "x"), 1.5);
  EXPECT_THROW(parse_double("1.5x", "s", "x"), Error);
  EXPECT_THROW(parse_double("", "s", "x"), Error);
  EXPECT_THROW(parse_double("nan", "s", "x"), Error);
  EXPECT_EQ(parse_int("-42", "s", "x"), -42);
  EXPECT_THROW(parse_int("4.2", "s", "x"), Error);
}

TEST(Parse, Lists) {
  const auto v = parse_double_list("1,-2.5,3e2", "s", "pose", 3);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_DOUBLE_EQ(v[2], 300.0);
  EXPECT_THROW(parse_double_list("1,2", "s", "pose", 3), Error);
  EXPECT_THROW(parse_double_list("1,,2", "s", "pose"), Error);
}

TEST(Parse, PathsAndWords) {
  EXPECT_EQ(file_extension("a/b.c/map.YAML"), ".yaml");
  EXPECT_EQ(file_extension("a/b.c/map"), "");
  EXPECT_EQ(resolve_beside("dir/map.yaml", "map.pgm"), "dir/map.pgm");
  EXPECT_EQ(resolve_beside("map.yaml", "/abs.pgm"), "/abs.pgm");
  EXPECT_EQ(split_whitespace(" a\tb  c\r\n"),
            (std::vector<std::string>{"a", "b", "c"}));
}

TEST(Parse, FormatDoubleRoundTripsExactly) {
  EXPECT_EQ(format_double(0.05), "0.05");
  EXPECT_EQ(format_double(-2.0), "-2");
  for (double v : {0.1, 1.0 / 3.0, -1e-300, 6.02214076e23, 0.196, -0.0}) {
    const double back = parse_double(format_double(v), "s", "x");
    EXPECT_EQ(back, v) << format_double(v);
    EXPECT_EQ(std::signbit(back), std::signbit(v));
  }
}

}  // namespace
}  // namespace ts
