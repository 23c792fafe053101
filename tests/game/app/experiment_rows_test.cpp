// What the manifest records of a simulated participant (experiment_rows.h).
#include "game/app/experiment_rows.h"

#include <gtest/gtest.h>

namespace hb::game::app {
namespace {

TEST(ExperimentRows, TheManifestCarriesTheSubjectsTraitsBesideItsParameters) {
  const player::PlayerParams p = player::draw_subject(player::Persona::kExpert, 4);
  const nlohmann::json j = player_params_json(p);
  EXPECT_EQ(j["persona"], "expert");
  ASSERT_TRUE(j.contains("traits"));
  EXPECT_EQ(j["traits"].size(), static_cast<std::size_t>(player::kTraitCount));
  for (const char* name : {"skill", "dominance", "trust", "attention", "carefulness", "vigour"}) {
    ASSERT_TRUE(j["traits"].contains(name)) << name;
  }
  EXPECT_EQ(j["traits"]["skill"].get<double>(), p.traits.at(player::Trait::kSkill));
  EXPECT_GT(j["traits"]["skill"].get<double>(), 1.0);  // the expert region
  EXPECT_EQ(j["traits"]["vigour"].get<double>(), p.traits.at(player::Trait::kVigour));
  EXPECT_EQ(j["visual_delay_s"].get<double>(), p.visual_delay_s);
}

}  // namespace
}  // namespace hb::game::app
