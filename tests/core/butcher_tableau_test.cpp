// Butcher tableaux: the presets' orders as found from the order conditions, and malformed
// tableaux rejected with the reason and the entry at fault.
#include "core/butcher_tableau.hpp"

#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace plume {
namespace {

struct PresetCase {
  const char* name;
  int order;
  int embedded_order;
  bool fsal;
};

class Presets : public ::testing::TestWithParam<PresetCase> {};

TEST_P(Presets, SatisfyTheOrderConditionsOfTheirOrderAndNoMore) {
  const PresetCase expected = GetParam();
  const ButcherTableau* t = find_butcher_tableau(expected.name);
  ASSERT_NE(t, nullptr);
  EXPECT_FALSE(t->find_defect().has_value());
  EXPECT_EQ(t->order, expected.order);
  EXPECT_EQ(t->embedded_order, expected.embedded_order);
  EXPECT_EQ(t->first_same_as_last(), expected.fsal);
}

INSTANTIATE_TEST_SUITE_P(
    Tableaux, Presets,
    ::testing::Values(PresetCase{"euler", 1, 0, false}, PresetCase{"midpoint", 2, 0, false},
                      PresetCase{"heun", 2, 0, false}, PresetCase{"ralston", 2, 0, false},
                      PresetCase{"kutta3", 3, 0, false}, PresetCase{"rk4", 4, 0, false},
                      PresetCase{"rk38", 4, 0, false}, PresetCase{"dopri54", 5, 4, true},
                      PresetCase{"bs32", 3, 2, true}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ButcherTableau, PresetsAreListedOnceByName) {
  EXPECT_EQ(butcher_tableau_presets().size(), 9u);
  for (const ButcherTableau* t : butcher_tableau_presets()) EXPECT_EQ(find_butcher_tableau(t->name), t);
  EXPECT_EQ(find_butcher_tableau("rk5"), nullptr);
}

TEST(ButcherTableau, DormandPrinceAtFixedStepsNeedsSixOfItsSevenStages) {
  EXPECT_EQ(tableaux::dormand_prince54().stages(), 7u);
  EXPECT_EQ(tableaux::dormand_prince54().solution_stages(), 6u);
  EXPECT_EQ(tableaux::rk4().solution_stages(), 4u);
}

TEST(ButcherTableau, OrderConditionsCatchAWrongWeight) {
  // RK4 with two weights traded: still consistent (sum 1) and symmetric enough for order 2,
  // but sum b_i c_i^2 = 1/3 fails.
  const std::vector<double> traded = {1.0 / 3, 1.0 / 6, 1.0 / 6, 1.0 / 3};
  EXPECT_EQ(runge_kutta_order(tableaux::rk4().a, traded), 2);
  EXPECT_EQ(runge_kutta_order(tableaux::rk4().a, std::vector<double>{0.5, 0.0, 0.0, 0.4}), 0);
}

// The reason validate() gives for a tableau, or "" when it accepts it.
std::string rejection(const ButcherTableau& t) {
  try {
    t.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

ButcherTableau heun_like() { return tableaux::heun(); }

TEST(ButcherTableau, RejectsANonSquareMatrix) {
  ButcherTableau t = heun_like();
  t.a[1] = {1.0};
  EXPECT_EQ(rejection(t), "Butcher tableau \"heun\": /a/1: expected 2 entries (A is square, 2 rows), got 1");
  t = heun_like();
  t.a.clear();
  EXPECT_EQ(rejection(t), "Butcher tableau \"heun\": /a: expected at least one stage (a row of A)");
}

TEST(ButcherTableau, RejectsAnEntryOnOrAboveTheDiagonal) {
  ButcherTableau t = heun_like();
  t.a[0][1] = 0.5;
  const std::string reason = rejection(t);
  EXPECT_NE(reason.find("/a/0/1: A must be strictly lower-triangular"), std::string::npos) << reason;
  EXPECT_NE(reason.find("got 0.5"), std::string::npos) << reason;
  t = heun_like();
  t.a[1][1] = 1.0;
  EXPECT_NE(rejection(t).find("/a/1/1: A must be strictly lower-triangular"), std::string::npos);
}

TEST(ButcherTableau, RejectsRowsThatDoNotSumToC) {
  ButcherTableau t = tableaux::rk4();
  t.c[2] = 0.75;
  const std::string reason = rejection(t);
  EXPECT_NE(reason.find("/c/2: each row of A must sum to its node c"), std::string::npos) << reason;
  EXPECT_NE(reason.find("row sums to 0.5, c is 0.75"), std::string::npos) << reason;
  t = tableaux::rk4();
  t.c[1] = 0.5 + 1e-13;  // within 1e-12
  EXPECT_EQ(rejection(t), "");
}

TEST(ButcherTableau, RejectsSizesThatDisagree) {
  ButcherTableau t = heun_like();
  t.c.push_back(1.0);
  EXPECT_NE(rejection(t).find("/c: expected one node per stage (2 rows of A), got 3"), std::string::npos);
  t = heun_like();
  t.b_hat = std::vector<double>{1.0};
  EXPECT_NE(rejection(t).find("/b_hat: expected one weight per stage (2 rows of A), got 1"), std::string::npos);
  t = heun_like();
  t.b.clear();
  EXPECT_NE(rejection(t).find("/b: expected one weight per stage (2 rows of A), got 0"), std::string::npos);
}

TEST(ButcherTableau, RejectsWeightsThatDoNotSumToOne) {
  ButcherTableau t = heun_like();
  t.b = {0.5, 0.4};
  EXPECT_NE(rejection(t).find("/b: the weights must sum to 1"), std::string::npos);
  t = heun_like();
  t.b_hat = std::vector<double>{1.0, 1.0};
  EXPECT_NE(rejection(t).find("/b_hat: the weights must sum to 1"), std::string::npos);
}

TEST(ButcherTableau, RejectsNonFiniteCoefficients) {
  ButcherTableau t = heun_like();
  t.a[1][0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(rejection(t).find("/a/1/0: expected a finite number"), std::string::npos);
}

TEST(ButcherTableau, MakeValidatesAndFindsTheOrder) {
  EXPECT_THROW(make_butcher_tableau("bad", {0.0}, {{1.0}}, {1.0}), std::invalid_argument);
  const ButcherTableau t = make_butcher_tableau("heun3", {0.0, 1.0 / 3, 2.0 / 3},
                                                {{0, 0, 0}, {1.0 / 3, 0, 0}, {0, 2.0 / 3, 0}}, {0.25, 0.0, 0.75});
  EXPECT_EQ(t.order, 3);
  EXPECT_EQ(t.embedded_order, 0);
}

}  // namespace
}  // namespace plume
