// The number grammar of scene files, --set values and plugin settings (core/NumberText.h): YAML
// 1.2 core forms read to the double strtod gives; forms YAML 1.1 readers would read differently,
// and values outside double's normal range, refused with their reason.
#include "core/NumberText.h"

#include <catch2/catch.hpp>

#include <limits>

using namespace grit;

namespace
{
std::string Why(const std::string& text)
{
    Real v = 0;
    std::string why;
    CHECK_FALSE(ParseNumberText(text, v, &why));
    return why;
}
} // namespace

TEST_CASE("Scene numbers read YAML 1.2 core forms exactly", "[core][numbers]")
{
    const std::pair<const char*, Real> forms[] = {
        {"0", 0.0},        {"-0", -0.0},       {"2.07e-5", 2.07e-5},
        {"+1.5", 1.5},     {".5", 0.5},        {"5.", 5.0},
        {"1E3", 1000.0},   {"980.33", 980.33}, {"0x10", 16.0},
        {"-0xff", -255.0}, {"0.25", 0.25},     {"2.2250738585072014e-308", 2.2250738585072014e-308}};
    for (const auto& [text, value] : forms)
    {
        Real v = -1;
        INFO(text);
        REQUIRE(ParseNumberText(text, v));
        CHECK(v == value); // bit for bit what strtod reads
    }
    long n = 0;
    CHECK((ParseIntegerText("42", n) && n == 42));
    CHECK((ParseIntegerText("-0x1F", n) && n == -31));
}

TEST_CASE("Scene numbers that YAML 1.1 or C would read otherwise are refused with the reason",
          "[core][numbers]")
{
    CHECK_THAT(Why("010"), Catch::Contains("leading zero") && Catch::Contains("octal 8"));
    CHECK_THAT(Why("00.5"), Catch::Contains("leading zero"));
    CHECK_THAT(Why("0o17"), Catch::Contains("0o octal"));
    CHECK_THAT(Why("0x1p-10"), Catch::Contains("C hex floats"));
    CHECK_THAT(Why(".inf"), Catch::Contains("infinity and NaN"));
    CHECK_THAT(Why("-.nan"), Catch::Contains("infinity and NaN"));
    CHECK_THAT(Why("1e400"), Catch::Contains("beyond the largest double"));
    CHECK_THAT(Why("1e-310"), Catch::Contains("below the smallest normal double"));
    CHECK_THAT(Why("1e"), Catch::Contains("exponent needs digits"));
    for (const char* bad : {"", "+", ".", "1.2.3", "1,5", " 1", "1 ", "0x", "1e5x", "inf", "nan", "1_000"})
    {
        Real v = 0;
        INFO("'" << bad << "'");
        CHECK_FALSE(ParseNumberText(bad, v));
    }
    long n = 0;
    std::string why;
    CHECK_FALSE(ParseIntegerText("1e3", n, &why));
    CHECK_FALSE(ParseIntegerText("1.0", n, &why));
    CHECK_FALSE(ParseIntegerText("99999999999999999999", n, &why));
    CHECK(why == "too large");
    CHECK_FALSE(ParseIntegerText("012", n, &why));
    CHECK_THAT(why, Catch::Contains("leading zero"));
}
