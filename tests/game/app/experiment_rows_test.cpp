// What the manifest records of a simulated participant, and what a block
// keeps of what it learnt (experiment_rows.h).
#include "game/app/experiment_rows.h"

#include <string>

#include <gtest/gtest.h>

#include "game/input_error.h"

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

// read back as dumped: a resumed study carries the same doubles on
TEST(ExperimentRows, WhatWasLearntReadsBackAsTheSameDoubles) {
  const player::Learnt l{0.1 + 0.2, 4.816543349849478, 0.5};
  const player::Learnt back =
      learnt_from_json(nlohmann::json::parse(learnt_json(l).dump()), "b01.rows.json");
  EXPECT_EQ(back.trust, l.trust);
  EXPECT_EQ(back.pace_u_per_s, l.pace_u_per_s);
  EXPECT_EQ(back.shortcut_scale, l.shortcut_scale);
}

TEST(ExperimentRows, RefusesWhatWasLearntOutOfItsRangeNamingTheField) {
  const auto message = [](nlohmann::json j) {
    try {
      learnt_from_json(j, "s001/b01.rows.json");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  const nlohmann::json good = learnt_json({0.5, 2.0, 1.0});
  nlohmann::json j = good;
  j["trust"] = 1.5;
  EXPECT_NE(message(j).find("learnt.trust"), std::string::npos) << message(j);
  j = good;
  j.erase("pace_u_per_s");
  EXPECT_NE(message(j).find("learnt.pace_u_per_s"), std::string::npos) << message(j);
  j = good;
  j["shortcut_scale"] = "half";
  EXPECT_NE(message(j).find("learnt.shortcut_scale"), std::string::npos) << message(j);
  EXPECT_NE(message(nlohmann::json(3)).find("s001/b01.rows.json"), std::string::npos);
  EXPECT_EQ(message(good), "accepted");
}

}  // namespace
}  // namespace hb::game::app
