#include <gtest/gtest.h>

#include <plume/scene_error.hpp>

#include "effects/scene/json_document.hpp"

namespace plume {
namespace {

std::string error_of(std::string_view text) {
  try {
    parse_json_document(text, "doc.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "no error";
}

TEST(EffectsJsonDocument, ParsesPlainJsonAndComments) {
  const auto doc = parse_json_document("{\n  // steps\n  \"a\": [1, 2.5, \"x\"], /* b */ \"b\": {\"c\": null}\n}", "doc.json");
  EXPECT_EQ(doc["a"][0].get<int>(), 1);
  EXPECT_EQ(doc["a"][1].get<double>(), 2.5);
  EXPECT_EQ(doc["a"][2].get<std::string>(), "x");
  EXPECT_TRUE(doc["b"]["c"].is_null());
}

TEST(EffectsJsonDocument, MalformedJsonNamesLineAndColumn) {
  // The '2' at line 3, column 7 is where a ':' was expected.
  const std::string e = error_of("{\n  \"dt\": 1,\n  \"x\" 2\n}");
  EXPECT_EQ(e.rfind("doc.json:3:7: malformed JSON: syntax error while parsing object separator", 0), 0u) << e;
  EXPECT_EQ(e.find("json.exception"), std::string::npos) << e;
}

TEST(EffectsJsonDocument, MalformedJsonOnTheFirstLine) {
  const std::string e = error_of("[1, 2,, 3]");
  EXPECT_EQ(e.rfind("doc.json:1:7: malformed JSON: ", 0), 0u) << e;
}

TEST(EffectsJsonDocument, TruncatedInputPointsPastTheEnd) {
  const std::string e = error_of("{\"a\": [1,\n");
  EXPECT_EQ(e.rfind("doc.json:2:1: malformed JSON: ", 0), 0u) << e;
  EXPECT_NE(e.find("end of input"), std::string::npos) << e;
}

TEST(EffectsJsonDocument, NumberBeyondDoubleRangeIsNamedByItsPath) {
  EXPECT_EQ(error_of("{\"dt\": 1e999}"), "doc.json: /dt: expected a finite number, got 1e999");
  EXPECT_EQ(error_of("{\"a\": [0, {\"b\": [1, -2e400]}]}"), "doc.json: /a/1/b/1: expected a finite number, got -2e400");
}

TEST(EffectsJsonDocument, DuplicateKeyIsAnError) {
  EXPECT_EQ(error_of("{\"e\": [{\"name\": \"a\", \"name\": \"b\"}]}"), "doc.json: /e/0/name: duplicate key");
}

TEST(EffectsJsonDocument, NestingIsLimitedToSixtyFourLevels) {
  const auto nested = [](std::size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); };
  EXPECT_TRUE(parse_json_document(nested(64), "doc.json").is_array());
  const std::string e = error_of("{\"a\": " + nested(100000) + "}");
  std::string pointer = "/a";
  for (int level = 1; level < 64; ++level) pointer += "/0";
  EXPECT_EQ(e, "doc.json: " + pointer + ": malformed JSON: arrays and objects nested deeper than 64 levels");
}

TEST(EffectsJsonDocument, PointerEscapesSlashAndTilde) {
  EXPECT_EQ(json_pointer_child("/a", "b/c~d"), "/a/b~1c~0d");
  EXPECT_EQ(json_pointer_child("", "x"), "/x");
}

}  // namespace
}  // namespace plume
