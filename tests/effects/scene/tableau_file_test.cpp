// Tableau files: a good one loads with its orders found, and every malformed one is
// rejected with the file, the JSON path and the reason.
#include <gtest/gtest.h>

#include <string>

#include <plume/scene_error.hpp>

#include "effects/scene/tableau_file.hpp"

namespace plume {
namespace {

std::string rejection(const std::string& text) {
  try {
    parse_tableau(text, "t.json");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

TEST(TableauFile, LoadsATableauAndFindsItsOrders) {
  const ButcherTableau t = parse_tableau(R"({
    // Bogacki-Shampine, written out by hand
    "name": "my_bs32",
    "c": [0, 0.5, 0.75, 1],
    "a": [[0, 0, 0, 0], [0.5, 0, 0, 0], [0, 0.75, 0, 0], [0.2222222222222222, 0.3333333333333333, 0.4444444444444444, 0]],
    "b": [0.2222222222222222, 0.3333333333333333, 0.4444444444444444, 0],
    "b_hat": [0.2916666666666667, 0.25, 0.3333333333333333, 0.125]
  })",
                                         "bs.json");
  EXPECT_EQ(t.name, "my_bs32");
  EXPECT_EQ(t.stages(), 4u);
  EXPECT_EQ(t.order, 3);
  EXPECT_EQ(t.embedded_order, 2);
  EXPECT_TRUE(t.first_same_as_last());
}

TEST(TableauFile, AnEmbeddedWeightRowIsOptional) {
  const ButcherTableau t = parse_tableau(R"({"name": "heun", "c": [0, 1], "a": [[0, 0], [1, 0]], "b": [0.5, 0.5]})", "h.json");
  EXPECT_FALSE(t.embedded());
  EXPECT_EQ(t.order, 2);
}

TEST(TableauFile, NamesTheEntryThatIsNotLowerTriangular) {
  EXPECT_EQ(rejection(R"({"name": "x", "c": [0, 1], "a": [[0, 0.5], [1, 0]], "b": [0.5, 0.5]})"),
            "t.json: /a/0/1: A must be strictly lower-triangular (an explicit stage uses only earlier stages): "
            "expected 0 on and above the diagonal, got 0.5");
}

TEST(TableauFile, NamesTheRowWhoseSumMissesC) {
  const std::string reason = rejection(R"({"name": "x", "c": [0, 0.5], "a": [[0, 0], [1, 0]], "b": [0.5, 0.5]})");
  EXPECT_EQ(reason.rfind("t.json: /c/1: each row of A must sum to its node c", 0), 0u) << reason;
}

TEST(TableauFile, NamesSizesThatDisagree) {
  EXPECT_EQ(rejection(R"({"name": "x", "c": [0, 1], "a": [[0, 0], [1]], "b": [0.5, 0.5]})"),
            "t.json: /a/1: expected 2 entries (A is square, 2 rows), got 1");
  EXPECT_EQ(rejection(R"({"name": "x", "c": [0, 1], "a": [[0, 0], [1, 0]], "b": [1]})"),
            "t.json: /b: expected one weight per stage (2 rows of A), got 1");
  EXPECT_EQ(rejection(R"({"name": "x", "c": [0, 1], "a": [[0, 0], [1, 0]], "b": [0.5, 0.5], "b_hat": [1]})"),
            "t.json: /b_hat: expected one weight per stage (2 rows of A), got 1");
}

TEST(TableauFile, NamesWeightsThatDoNotSumToOne) {
  const std::string reason = rejection(R"({"name": "x", "c": [0, 1], "a": [[0, 0], [1, 0]], "b": [0.5, 0.6]})");
  EXPECT_EQ(reason.rfind("t.json: /b: the weights must sum to 1", 0), 0u) << reason;
}

TEST(TableauFile, NamesMalformedJsonAndWrongTypes) {
  EXPECT_EQ(rejection(R"({"name": "x", "c": [0, 1], "a": [[0, 0], [1, "one"]], "b": [0.5, 0.5]})"),
            "t.json: /a/1/1: expected a number, got a string");
  EXPECT_EQ(rejection(R"({"name": "x", "c": [0, 1], "a": [[0, 0], [1, 0]]})"), "t.json: missing key \"b\"");
  EXPECT_EQ(rejection(R"({"name": "x", "c": [0, 1], "a": [[0, 0], [1, 0]], "b": [0.5, 0.5], "bhat": [1, 0]})"),
            "t.json: /bhat: unknown key (did you mean \"b_hat\"?)");
  EXPECT_EQ(rejection(R"({"name": "two words", "c": [0], "a": [[0]], "b": [1]})"),
            "t.json: /name: expected a name of letters, digits, '_', '-' and '.', got \"two words\"");
  EXPECT_EQ(rejection(R"({"name": "x", "c": [0], "a": [[0]], "b": [1],})").rfind("t.json:1:", 0), 0u);
}

TEST(TableauFile, AnUnreadableFileSaysSo) {
  try {
    load_tableau("/nonexistent/t.json");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "cannot read tableau file \"/nonexistent/t.json\": No such file or directory");
  }
}

}  // namespace
}  // namespace plume
