#include "io/toml_text.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace boidloop::io {
namespace {

TEST(TomlText, RealsReadBackAsTheSameFloat) {
  EXPECT_EQ(show_real(0.2), "0.2");
  EXPECT_EQ(show_real(20.0), "20.0");  // without ".0" TOML would read an integer
  EXPECT_EQ(show_real(1e-05), "1e-05");
  EXPECT_EQ(show_real(-3.5), "-3.5");
  for (const double v : {0.1 + 0.2, 1.0 / 3.0, 6.02214076e23}) {
    const auto t = toml::parse("x = " + show_real(v));
    ASSERT_TRUE(t["x"].is_floating_point()) << show_real(v);
    EXPECT_EQ(t["x"].value<double>().value(), v) << show_real(v);
  }
}

TEST(TomlText, ValuesOnOneLine) {
  const auto t = toml::parse(R"(r = 2.0
i = 7
s = "x"
b = false
a = [1, 2]
[tab]
k = 1)");
  EXPECT_EQ(show_value(*t.get("r")), "2.0");
  EXPECT_EQ(show_value(*t.get("i")), "7");
  EXPECT_EQ(show_value(*t.get("s")), "\"x\"");
  EXPECT_EQ(show_value(*t.get("b")), "false");
  EXPECT_EQ(show_value(*t.get("a")).find('\n'), std::string::npos);
  EXPECT_EQ(show_value(*t.get("tab")), "{...}");
}

}  // namespace
}  // namespace boidloop::io
