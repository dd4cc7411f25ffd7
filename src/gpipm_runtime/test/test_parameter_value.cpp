#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "gpipm/parameter_value.hpp"

namespace gpipm {
namespace {

TEST(ParameterValue, ConstructorsPickTheType) {
  EXPECT_EQ(ParameterValue().type(), ParameterType::NotSet);
  EXPECT_EQ(ParameterValue(true).type(), ParameterType::Bool);
  EXPECT_EQ(ParameterValue(3).type(), ParameterType::Integer);
  EXPECT_EQ(ParameterValue(std::int64_t{3}).type(), ParameterType::Integer);
  EXPECT_EQ(ParameterValue(3u).type(), ParameterType::Integer);
  EXPECT_EQ(ParameterValue(2.5).type(), ParameterType::Double);
  EXPECT_EQ(ParameterValue(2.5f).type(), ParameterType::Double);
  EXPECT_EQ(ParameterValue("abc").type(), ParameterType::String);
  EXPECT_EQ(ParameterValue(std::string("abc")).type(), ParameterType::String);
  EXPECT_EQ(ParameterValue(std::vector<std::uint8_t>{1, 2}).type(), ParameterType::ByteArray);
  EXPECT_EQ(ParameterValue(std::vector<bool>{true}).type(), ParameterType::BoolArray);
  EXPECT_EQ(ParameterValue(std::vector<int>{1, 2}).type(), ParameterType::IntegerArray);
  EXPECT_EQ(ParameterValue(std::vector<std::int64_t>{1}).type(), ParameterType::IntegerArray);
  EXPECT_EQ(ParameterValue(std::vector<double>{1.0}).type(), ParameterType::DoubleArray);
  EXPECT_EQ(ParameterValue(std::vector<std::string>{"a"}).type(), ParameterType::StringArray);
  EXPECT_EQ(ParameterValue(std::vector<const char*>{"a", "b"}).type(), ParameterType::StringArray);
}

TEST(ParameterValue, UnsignedTooLargeForInt64Throws) {
  EXPECT_THROW(ParameterValue(std::numeric_limits<std::uint64_t>::max()), ParameterTypeError);
}

TEST(ParameterValue, GetReturnsTheValue) {
  EXPECT_EQ(ParameterValue(true).get<bool>(), true);
  EXPECT_EQ(ParameterValue(-7).get<std::int64_t>(), -7);
  EXPECT_EQ(ParameterValue(-7).get<int>(), -7);
  EXPECT_EQ(ParameterValue("x").get<std::string>(), "x");
  EXPECT_EQ(ParameterValue(std::vector<int>{1, 2}).get<std::vector<std::int64_t>>(),
            (std::vector<std::int64_t>{1, 2}));
}

TEST(ParameterValue, IntegerReadsAsDoubleButNotTheOtherWay) {
  EXPECT_DOUBLE_EQ(ParameterValue(2).get<double>(), 2.0);
  EXPECT_EQ(ParameterValue(std::vector<int>{1, 2}).get<std::vector<double>>(),
            (std::vector<double>{1.0, 2.0}));
  EXPECT_THROW(ParameterValue(2.0).get<std::int64_t>(), ParameterTypeError);
  EXPECT_THROW(ParameterValue(true).get<std::int64_t>(), ParameterTypeError);
  EXPECT_THROW(ParameterValue("3").get<std::int64_t>(), ParameterTypeError);
}

TEST(ParameterValue, TypeErrorNamesExpectedAndActualType) {
  try {
    ParameterValue("abc").get<double>();
    FAIL() << "expected ParameterTypeError";
  } catch (const ParameterTypeError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("a string"), std::string::npos) << message;
    EXPECT_NE(message.find("as a double"), std::string::npos) << message;
    EXPECT_NE(message.find("abc"), std::string::npos) << message;
  }
}

TEST(ParameterValue, GetIntChecksRange) {
  EXPECT_THROW(ParameterValue(std::int64_t{1} << 40).get<int>(), ParameterTypeError);
}

TEST(ParameterValue, EmptyArrayReadsAsAnyArrayType) {
  const ParameterValue empty(std::vector<std::string>{});
  EXPECT_TRUE(empty.get<std::vector<double>>().empty());
  EXPECT_TRUE(empty.get<std::vector<bool>>().empty());
  EXPECT_EQ(empty, ParameterValue(std::vector<std::int64_t>{}));
  EXPECT_THROW(empty.get<std::string>(), ParameterTypeError);
}

TEST(ParameterValue, EqualityIsTypeStrict) {
  EXPECT_EQ(ParameterValue(2), ParameterValue(std::int64_t{2}));
  EXPECT_NE(ParameterValue(2), ParameterValue(2.0));
  EXPECT_NE(ParameterValue("2"), ParameterValue(2));
  EXPECT_NE(ParameterValue(std::vector<int>{1}), ParameterValue(std::vector<int>{2}));
}

TEST(ParameterValue, ToStringIsYamlFlow) {
  EXPECT_EQ(ParameterValue(true).to_string(), "true");
  EXPECT_EQ(ParameterValue(-3).to_string(), "-3");
  EXPECT_EQ(ParameterValue(2.0).to_string(), "2.0");
  EXPECT_EQ(ParameterValue(0.25).to_string(), "0.25");
  EXPECT_EQ(ParameterValue(std::numeric_limits<double>::infinity()).to_string(), ".inf");
  EXPECT_EQ(ParameterValue("abc").to_string(), "abc");
  EXPECT_EQ(ParameterValue("true").to_string(), "'true'");
  EXPECT_EQ(ParameterValue("3").to_string(), "'3'");
  EXPECT_EQ(ParameterValue("it's").to_string(), "it's");
  EXPECT_EQ(ParameterValue("a: b").to_string(), "'a: b'");
  EXPECT_EQ(ParameterValue("").to_string(), "''");
  EXPECT_EQ(ParameterValue(std::vector<int>{1, 2}).to_string(), "[1, 2]");
  EXPECT_EQ(ParameterValue(std::vector<std::string>{"a b", "c,d", "x"}).to_string(),
            "[a b, 'c,d', x]");
  EXPECT_EQ(ParameterValue(std::vector<std::uint8_t>{1, 2, 3}).to_string(), "!!binary AQID");
}

class RoundTrip : public ::testing::TestWithParam<ParameterValue> {};

TEST_P(RoundTrip, ParseOfToStringGivesTheSameValue) {
  const ParameterValue& value = GetParam();
  const std::string text = value.to_string();
  const ParameterValue parsed = parse_parameter_value(text);
  EXPECT_EQ(parsed.type(), value.type()) << text;
  EXPECT_EQ(parsed, value) << text;
}

INSTANTIATE_TEST_SUITE_P(
    Values, RoundTrip,
    ::testing::Values(ParameterValue(true), ParameterValue(false), ParameterValue(0),
                      ParameterValue(std::numeric_limits<std::int64_t>::min()),
                      ParameterValue(std::numeric_limits<std::int64_t>::max()),
                      ParameterValue(2.0), ParameterValue(-0.1), ParameterValue(1e-30),
                      ParameterValue(6.02e23), ParameterValue(-std::numeric_limits<double>::infinity()),
                      ParameterValue("plain"), ParameterValue("true"), ParameterValue("null"),
                      ParameterValue("~"), ParameterValue("1e3"), ParameterValue(""),
                      ParameterValue(" padded "), ParameterValue("it's 'quoted'"),
                      ParameterValue("#comment"), ParameterValue("a #b"), ParameterValue("[x]"),
                      ParameterValue("line\nbreak\ttab"), ParameterValue("- dash"),
                      ParameterValue("$(var scene)"),
                      ParameterValue(std::vector<std::uint8_t>{0, 255, 7}),
                      ParameterValue(std::vector<bool>{true, false}),
                      ParameterValue(std::vector<int>{-1, 0, 1}),
                      ParameterValue(std::vector<double>{0.5, 2.0}),
                      ParameterValue(std::vector<std::string>{"a", "1", "", "x, y", "no"})));

TEST(ParseParameterValue, TypesScalarsAsRosDoes) {
  EXPECT_EQ(parse_parameter_value("true"), ParameterValue(true));
  EXPECT_EQ(parse_parameter_value("False"), ParameterValue(false));
  EXPECT_EQ(parse_parameter_value("3"), ParameterValue(3));
  EXPECT_EQ(parse_parameter_value("-3"), ParameterValue(-3));
  EXPECT_EQ(parse_parameter_value("0x1F"), ParameterValue(31));
  EXPECT_EQ(parse_parameter_value("3.0"), ParameterValue(3.0));
  EXPECT_EQ(parse_parameter_value("1e-3"), ParameterValue(1e-3));
  EXPECT_EQ(parse_parameter_value(".5"), ParameterValue(0.5));
  EXPECT_EQ(parse_parameter_value("abc"), ParameterValue("abc"));
  EXPECT_EQ(parse_parameter_value("'3'"), ParameterValue("3"));
  EXPECT_EQ(parse_parameter_value("\"true\""), ParameterValue("true"));
  EXPECT_EQ(parse_parameter_value("!!str 3"), ParameterValue("3"));
  EXPECT_EQ(parse_parameter_value("!!float 3"), ParameterValue(3.0));
  // YAML 1.2 core schema: these stay strings.
  EXPECT_EQ(parse_parameter_value("yes"), ParameterValue("yes"));
  EXPECT_EQ(parse_parameter_value("on"), ParameterValue("on"));
  EXPECT_EQ(parse_parameter_value("1_000"), ParameterValue("1_000"));
  EXPECT_TRUE(std::isnan(parse_parameter_value(".nan").get<double>()));
}

TEST(ParseParameterValue, TypesSequences) {
  EXPECT_EQ(parse_parameter_value("[1, 2]"), ParameterValue(std::vector<int>{1, 2}));
  EXPECT_EQ(parse_parameter_value("[1, 2.5]"), ParameterValue(std::vector<double>{1.0, 2.5}));
  EXPECT_EQ(parse_parameter_value("[true, false]"), ParameterValue(std::vector<bool>{true, false}));
  EXPECT_EQ(parse_parameter_value("[a, '1']"), ParameterValue(std::vector<std::string>{"a", "1"}));
  EXPECT_EQ(parse_parameter_value("[]").type(), ParameterType::StringArray);
}

void expect_value_error(const std::string& text, const std::string& fragment) {
  try {
    parse_parameter_value(text);
    ADD_FAILURE() << "no error for " << text;
  } catch (const ParameterYamlError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
        << "text: " << text << "\nmessage: " << e.what();
  }
}

TEST(ParseParameterValue, RejectsWhatIsNoParameterValue) {
  expect_value_error("", "empty or null");
  expect_value_error("~", "empty or null");
  expect_value_error("{a: 1}", "map");
  expect_value_error("[1, [2]]", "nested sequence");
  expect_value_error("[1, {a: 2}]", "is a map");
  expect_value_error("[1, abc]", "mixed array");
  expect_value_error("[true, 1]", "mixed array");
  expect_value_error("[1, ~]", "null");
  expect_value_error("[1, 2", "invalid parameter value");
  expect_value_error("99999999999999999999", "out of range");
  expect_value_error("!!int abc", "tagged !!int");
  expect_value_error("!custom 3", "unsupported YAML tag");
}

TEST(ParseParameterValue, MixedArrayErrorNamesElementAndPosition) {
  try {
    parse_parameter_value("[1, 2, x]");
    FAIL();
  } catch (const ParameterYamlError& e) {
    EXPECT_NE(std::string(e.what()).find("element [2]"), std::string::npos) << e.what();
    EXPECT_EQ(e.line(), 1);
    EXPECT_EQ(e.column(), 8);
  }
}

TEST(ParameterType, Names) {
  EXPECT_STREQ(to_string(ParameterType::IntegerArray), "integer array");
  EXPECT_EQ(with_article(ParameterType::Integer), "an integer");
  EXPECT_EQ(with_article(ParameterType::String), "a string");
}

}  // namespace
}  // namespace gpipm
