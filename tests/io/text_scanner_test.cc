#include "symmat/io/text_scanner.h"

#include <gtest/gtest.h>

#include <string>

namespace symmat {
namespace io_internal {
namespace {

TEST(TokenReader, ReadsNumbersAcrossLinesAndComments) {
  const std::string text = "3 # count\n  1.5e-3 +2\n\n-7 # end\n";
  std::string error;
  TokenReader in(text, '#', "part.node", &error);
  int64_t count = 0, last = 0;
  double x = 0, y = 0;
  ASSERT_TRUE(in.ReadInt(&count, "the count")) << error;
  ASSERT_TRUE(in.ReadDouble(&x, "x")) << error;
  ASSERT_TRUE(in.ReadDouble(&y, "y")) << error;
  ASSERT_TRUE(in.ReadInt(&last, "the last value")) << error;
  EXPECT_EQ(count, 3);
  EXPECT_EQ(x, 1.5e-3);
  EXPECT_EQ(y, 2.0);
  EXPECT_EQ(last, -7);
  EXPECT_EQ(in.line(), 4);
  EXPECT_EQ(in.source(), "part.node");
  EXPECT_TRUE(error.empty());
}

TEST(TokenReader, NamesTheSourceTheLineAndWhatItExpected) {
  const std::string text = "4\n2.5 abc\n";
  std::string error;
  TokenReader in(text, '#', "part.node", &error);
  int64_t value = 0;
  ASSERT_TRUE(in.ReadInt(&value, "the count"));
  EXPECT_FALSE(in.ReadInt(&value, "a vertex index"));  // 2.5 is no integer
  EXPECT_EQ(error, "part.node:2: expected a vertex index, found '2.5'");
  double x = 0;
  EXPECT_FALSE(in.ReadDouble(&x, "a coordinate"));
  EXPECT_EQ(error, "part.node:2: expected a coordinate, found 'abc'");
  EXPECT_FALSE(in.ReadDouble(&x, "a coordinate"));
  // At the end of the file, the line after the last one.
  EXPECT_EQ(error, "part.node:3: unexpected end of file, expected a coordinate");
  EXPECT_FALSE(in.FailAt(1, "the count is wrong"));
  EXPECT_EQ(error, "part.node:1: the count is wrong");
}

}  // namespace
}  // namespace io_internal
}  // namespace symmat
