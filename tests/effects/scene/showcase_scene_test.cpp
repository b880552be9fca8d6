#include <gtest/gtest.h>

#include <set>
#include <string>

#include "effects/scene/showcase_scene.hpp"
#include "tests/effects/plume_program.hpp"

namespace plume {
namespace {

TEST(ShowcaseScene, IsScenesShowcaseJsonAsBuilt) {
  EXPECT_EQ(showcase_scene_text(), testing_support::read_file(testing_support::scene_path("showcase.json")));
}

TEST(ShowcaseScene, ShowsOffTheCampfireSmokeSnowFireworksAndAClothBanner) {
  const Scene scene = showcase_scene();
  std::set<std::string> types;
  for (std::size_t i = 0; i < scene.effect_count(); ++i) types.emplace(scene.effect_type(i));
  EXPECT_EQ(types, (std::set<std::string>{"cloth", "fire", "fireworks", "smoke", "snow"}));
  EXPECT_EQ(scene.fps(), 30.0);
  EXPECT_NEAR(static_cast<double>(scene.steps()) * scene.dt(), 12.0, 1e-9);
}

}  // namespace
}  // namespace plume
