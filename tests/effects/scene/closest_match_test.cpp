#include <gtest/gtest.h>

#include <array>

#include "effects/scene/closest_match.hpp"

namespace plume {
namespace {

TEST(EffectsClosestMatch, EditDistanceCountsInsertionsDeletionsAndSubstitutions) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("dt", ""), 2u);
  EXPECT_EQ(edit_distance("", "seed"), 4u);
  EXPECT_EQ(edit_distance("integrater", "integrator"), 1u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
  EXPECT_EQ(edit_distance("steps", "step"), 1u);
}

TEST(EffectsClosestMatch, SuggestsTheNearestCloseCandidate) {
  const std::array<std::string_view, 4> keys = {"dt", "integrator", "seed", "steps"};
  EXPECT_EQ(closest_match("integrater", keys), "integrator");
  EXPECT_EQ(closest_match("step", keys), "steps");
  EXPECT_EQ(closest_match("sed", keys), "seed");
}

TEST(EffectsClosestMatch, DoesNotSuggestFarOrOneLetterWords) {
  const std::array<std::string_view, 3> keys = {"x", "v", "mass"};
  EXPECT_FALSE(closest_match("colour", keys));
  EXPECT_FALSE(closest_match("y", keys));  // one letter from "x", but no evidence of intent
  EXPECT_EQ(closest_match("mas", keys), "mass");
}

}  // namespace
}  // namespace plume
