// config::parseNumberList: the command line's "a,b,c" lists, and errors that name the option and
// what is wrong.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "naokick/config/number_list.hpp"

namespace naokick::config {
namespace {

/// The message of the error parsing `text` as `count` numbers for "--ball", or "no error".
std::string error(const std::string& text, std::size_t count) {
  try {
    (void)parseNumberList(text, count, "--ball");
  } catch (const NumberListError& e) {
    return e.what();
  }
  return "no error";
}

TEST(NumberList, ReadsCommaSeparatedNumbers) {
  EXPECT_EQ(parseNumberList("0.1,-0.2,3e-2", 3, "--x"), (std::vector<double>{0.1, -0.2, 0.03}));
  EXPECT_EQ(parseNumberList(" 2 ,\t0 ", 2, "--x"), (std::vector<double>{2.0, 0.0}));
  EXPECT_EQ(parseNumberList("+1.5,-0", 2, "--x"), (std::vector<double>{1.5, 0.0}));
  EXPECT_EQ(parseNumberList("7", 1, "--x"), (std::vector<double>{7.0}));
}

TEST(NumberList, NotANumberIsNamedWithItsPlace) {
  EXPECT_EQ(error("0.15,x", 2), "--ball: item 2 'x' is not a number");
  EXPECT_EQ(error("0.15m,0", 2), "--ball: item 1 '0.15m' is not a number");
  EXPECT_EQ(error("1 2,3", 2), "--ball: item 1 '1 2' is not a number");
  EXPECT_EQ(error("+-1,0", 2), "--ball: item 1 '+-1' is not a number");
  EXPECT_EQ(error("0x10,0", 2), "--ball: item 1 '0x10' is not a number");
}

TEST(NumberList, EmptyItemsAreNamed) {
  EXPECT_EQ(error("", 2), "--ball: item 1 is empty");
  EXPECT_EQ(error("1,,2", 3), "--ball: item 2 is empty");
  EXPECT_EQ(error("1,2,", 2), "--ball: item 3 is empty");
}

TEST(NumberList, NonFiniteNumbersAreRefused) {
  EXPECT_EQ(error("nan,0", 2), "--ball: item 1 'nan' is not finite");
  EXPECT_EQ(error("0,-inf", 2), "--ball: item 2 '-inf' is not finite");
  EXPECT_EQ(error("1e999,0", 2), "--ball: item 1 '1e999' is out of the range of a double");
}

TEST(NumberList, WrongCountIsNamed) {
  EXPECT_EQ(error("1,2,3", 2), "--ball: expected 2 comma-separated numbers, got 3");
  EXPECT_EQ(error("1", 2), "--ball: expected 2 comma-separated numbers, got 1");
}

TEST(NumberList, TheErrorIsAnInvalidArgument) {
  EXPECT_THROW((void)parseNumberList("a", 1, "--x"), std::invalid_argument);
}

}  // namespace
}  // namespace naokick::config
