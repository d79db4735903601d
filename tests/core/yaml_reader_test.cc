// Strict YAML reading: locations, unknown keys, wrong types, missing keys, syntax errors.
#include "engine/core/yaml_reader.h"

#include <gtest/gtest.h>

namespace flotilla {
namespace {

TEST(YamlReader, ReadsTypedValues) {
  YamlValue v = load_yaml_text("a: 1.5\nb: 3\nc: true\nd: hello\ne: [1, 2]\n", "t.yaml");
  DiagnosticSink sink;
  MapReader m(v, sink, "root");
  EXPECT_DOUBLE_EQ(*m.required_double("a"), 1.5);
  EXPECT_EQ(*m.required_int("b"), 3);
  EXPECT_TRUE(m.optional_bool("c", false));
  EXPECT_EQ(*m.required_string("d"), "hello");
  auto e = m.get("e").as_vector(sink, "e", 2);
  ASSERT_TRUE(e);
  EXPECT_DOUBLE_EQ((*e)[1], 2.0);
  m.finish();
  EXPECT_FALSE(sink.has_errors());
}

TEST(YamlReader, UnknownKeyWithHintAndLocation) {
  YamlValue v = load_yaml_text("mass: 1\nmas_kg: 2\n", "m.yaml");
  DiagnosticSink sink;
  MapReader m(v, sink, "boat");
  m.optional_double("mass", 0);
  m.optional_double("mass_kg", 0);
  m.finish();
  ASSERT_EQ(sink.diagnostics().size(), 1u);
  EXPECT_EQ(sink.diagnostics()[0].format(),
            "m.yaml:2:1: error: unknown key 'mas_kg' in boat\n  hint: did you mean 'mass_kg'?");
}

TEST(YamlReader, WrongTypeIsReportedAtTheValue) {
  YamlValue v = load_yaml_text("x:\n  speed: fast\n", "w.yaml");
  DiagnosticSink sink;
  MapReader m(v, sink, "root");
  MapReader x(m.get("x"), sink, "x");
  EXPECT_DOUBLE_EQ(x.optional_double("speed", 7.0), 7.0);
  ASSERT_EQ(sink.diagnostics().size(), 1u);
  EXPECT_EQ(sink.diagnostics()[0].format(),
            "w.yaml:2:10: error: x.speed must be a number, got 'fast'");
}

TEST(YamlReader, QuotedNumberIsAString) {
  YamlValue v = load_yaml_text("n: \"3\"\n", "q.yaml");
  DiagnosticSink sink;
  MapReader m(v, sink, "root");
  EXPECT_FALSE(m.required_int("n").has_value());
  EXPECT_TRUE(sink.has_errors());
}

TEST(YamlReader, MissingKeyPointsAtTheMapping) {
  YamlValue v = load_yaml_text("boat:\n  name: a\n", "b.yaml");
  DiagnosticSink sink;
  MapReader m(v, sink, "root");
  MapReader b(m.get("boat"), sink, "boat");
  b.required_string("name");
  b.required_string("model");
  ASSERT_EQ(sink.diagnostics().size(), 1u);
  EXPECT_EQ(sink.diagnostics()[0].format(), "b.yaml:2:3: error: boat is missing the key 'model'");
}

TEST(YamlReader, SyntaxErrorThrowsWithLocation) {
  try {
    load_yaml_text("a: [1, 2\nb: 3\n", "s.yaml");
    FAIL() << "expected LoadError";
  } catch (const LoadError& e) {
    const std::string msg = e.what();
    EXPECT_TRUE(msg.starts_with("s.yaml:")) << msg;
    EXPECT_NE(msg.find("error: invalid YAML"), std::string::npos) << msg;
  }
}

TEST(YamlReader, MissingFile) {
  try {
    load_yaml_file("/nonexistent/file.yaml");
    FAIL();
  } catch (const LoadError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/file.yaml: error: cannot read file");
  }
}

TEST(YamlReader, NotAMapping) {
  YamlValue v = load_yaml_text("- 1\n- 2\n", "l.yaml");
  DiagnosticSink sink;
  MapReader m(v, sink, "scenario");
  EXPECT_FALSE(m.ok());
  EXPECT_EQ(sink.diagnostics()[0].format(),
            "l.yaml:1:1: error: scenario must be a mapping (key: value), got a list");
}

// The formatted diagnostics of `sink`, one per line.
std::string formatted(const DiagnosticSink& sink) {
  std::string out;
  for (const Diagnostic& d : sink.diagnostics()) out += (out.empty() ? "" : "\n") + d.format();
  return out;
}

TEST(YamlReaderBounds, NamesTheEndThatWasCrossed) {
  YamlValue v = load_yaml_text("a: 2e9\nb: -1\nc: 0\nd: 1.5\ne: 5\n", "b.yaml");
  DiagnosticSink sink;
  MapReader m(v, sink, "r");
  EXPECT_EQ(m.optional_double("a", Bounds::positive(1e7).hint_above("too long"), 3.0), 3.0);
  EXPECT_EQ(m.optional_double("b", Bounds::non_negative(), 3.0), 3.0);
  EXPECT_EQ(m.optional_double("c", Bounds::at_least(1e-5, 1.0), 3.0), 3.0);
  EXPECT_EQ(m.optional_double("d", Bounds::in(0.0, 1.0), 3.0), 3.0);
  EXPECT_EQ(m.optional_double("e", Bounds::in(0.0, 10.0), 3.0), 5.0);
  EXPECT_EQ(formatted(sink),
            "b.yaml:1:4: error: r.a must be <= 1e+07, got 2e+09\n  hint: too long\n"
            "b.yaml:2:4: error: r.b must be >= 0, got -1\n"
            "b.yaml:3:4: error: r.c must be > 0, got 0\n"
            "b.yaml:4:4: error: r.d must be in [0, 1], got 1.5");
}

TEST(YamlReaderBounds, IntegersAreCheckedAsIntegers) {
  YamlValue v = load_yaml_text("n: 2.5\nm: 100000\nk: 1\nj: 7\n", "i.yaml");
  DiagnosticSink sink;
  MapReader m(v, sink, "r");
  EXPECT_EQ(m.optional_int("n", Bounds::in(0, 10), 4), 4);
  EXPECT_EQ(m.optional_int("m", Bounds::in(0, 10000), 4), 4);
  EXPECT_EQ(m.optional_int("k", Bounds::at_least(2, 10).hint_below("two at least"), 4), 4);
  EXPECT_EQ(m.optional_int("j", Bounds::in(0, 10), 4), 7);
  EXPECT_EQ(formatted(sink),
            "i.yaml:1:4: error: r.n must be an integer, got '2.5'\n"
            "i.yaml:2:4: error: r.m must be between 0 and 10000, got 100000\n"
            "i.yaml:3:4: error: r.k must be >= 2, got 1\n  hint: two at least");
}

enum class Colour { kRed, kGreen };

TEST(YamlReaderChoice, OneFormatForEveryEnum) {
  YamlValue v = load_yaml_text("a: green\nb: gren\nc: blue\nd: [1]\n", "c.yaml");
  DiagnosticSink sink;
  MapReader m(v, sink, "r");
  const Choices<Colour> colours = {{"red", Colour::kRed}, {"green", Colour::kGreen}};
  EXPECT_EQ(m.optional_choice("a", "colour", colours), Colour::kGreen);
  EXPECT_EQ(m.optional_choice("b", "colour", colours), std::nullopt);
  EXPECT_EQ(m.optional_choice("c", "colour", colours), std::nullopt);
  EXPECT_EQ(m.optional_choice("d", "colour", colours), std::nullopt);
  EXPECT_EQ(m.optional_choice("absent", "colour", colours), std::nullopt);
  EXPECT_EQ(formatted(sink),
            "c.yaml:2:4: error: r.b: unknown colour 'gren'\n  hint: did you mean 'green'?\n"
            "c.yaml:3:4: error: r.c: unknown colour 'blue'\n  hint: one of: red, green\n"
            "c.yaml:4:4: error: r.d must be a string, got a list");
}

}  // namespace
}  // namespace flotilla
