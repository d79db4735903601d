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

}  // namespace
}  // namespace flotilla
