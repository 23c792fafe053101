#include "game/config.h"

#include <gtest/gtest.h>

#include "game/input_error.h"

namespace hb::game {
namespace {

InputError error_of(const std::string& text) {
  ModelParams p = default_params(GameVersion::kModified);
  try {
    apply_config_text(text, "c.json", p);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return InputError("", 0, "", "");
}

TEST(Config, OverridesParametersByName) {
  ModelParams p = default_params(GameVersion::kModified);
  apply_config_text(R"({"negotiation": {"k_on_N_per_u": 0.7},
                        "stiffness": {"k_hn_N_per_u": [0.1, 0.2], "k_cn_N_per_u": 0.3},
                        "controller": {"path_u": [[1, 2], [3, 4]], "loop": true}})",
                    "c.json", p);
  EXPECT_EQ(p.negotiation.k_on_N_per_u, 0.7);
  EXPECT_EQ(p.stiffness.k_hn_N_per_u, Eigen::Vector2d(0.1, 0.2));
  EXPECT_EQ(p.stiffness.k_cn_N_per_u, Eigen::Vector2d(0.3, 0.3));
  // the stiffness's home is the condition's role model: unset, no override
  EXPECT_FALSE(default_params(GameVersion::kModified).stiffness.k_hn_N_per_u);
  ASSERT_EQ(p.path_points_u.size(), 2u);
  EXPECT_EQ(p.path_points_u[1], Eigen::Vector2d(3.0, 4.0));
  EXPECT_TRUE(p.path.loop);
  // untouched keys keep their defaults
  EXPECT_EQ(p.board.width_u, 80.0);
}

TEST(Config, RejectsUnknownKeysWrongTypesAndBadValuesWithTheirLine) {
  struct Case {
    const char* text;
    int line;
    const char* field;
  };
  const Case cases[] = {
      {"{\n \"board\": {\n  \"widht_u\": 3}}", 3, "board.widht_u"},
      {"{\"colour\": {}}", 1, "colour"},
      {"{\n\"board\": {\"width_u\": -1}}", 2, "board.width_u"},
      {"{\"board\": {\"ball_mass_kg\": 0}}", 1, "board.ball_mass_kg"},
      {"{\"board\": {\"width_u\": \"wide\"}}", 1, "board.width_u"},
      {"{\"stiffness\": {\"k_hn_N_per_u\": [1]}}", 1, "stiffness.k_hn_N_per_u"},
      {"{\"board\": {\"restitution\": 1.5}}", 1, "board.restitution"},
      {"{\"board\": {\"velocity_iterations\": 2.5}}", 1, "board.velocity_iterations"},
      {"{\"board\": 3}", 1, "board"},
      {"{\n\n\"board\": {,}}", 3, ""},
      {"{\"board\": {\"width_u\": 1e999}}", 1, "board.width_u"},
      {"{\"hand\": {\n\"m_per_u\": 1e-999}}", 2, "hand.m_per_u"},
      {"{\"board\": {\"width_u\": 40,\n\"width_u\": 50}}", 2, "board.width_u"},
      {"{\"board\": {},\n\"tilt\": {},\n\"board\": {}}", 3, "board"},
      {"{\"board\": {\"width_u\": 1e6}}", 1, "board.width_u"},
      {"{\"board\": {\"friction\": 11}}", 1, "board.friction"},
      {"{\"board\": {\"velocity_iterations\": 1e20}}", 1, "board.velocity_iterations"},
      {"{\"board\": {\"position_iterations\": 5000000000}}", 1, "board.position_iterations"},
      {"{\"board\": {\"position_iterations\": 0}}", 1, "board.position_iterations"},
      {"{\"tilt\": {\"max_tilt_rad\": 0}}", 1, "tilt.max_tilt_rad"},
      {"{\"negotiation\": {\"kp_ct_per_s2\": 1e7}}", 1, "negotiation.kp_ct_per_s2"},
      {"{\"negotiation\": {\"kd_ct_per_s\": 101}}", 1, "negotiation.kd_ct_per_s"},
      {"{\"stiffness\": {\"k_cn_N_per_u\": [0, 101]}}", 1, "stiffness.k_cn_N_per_u[1]"},
      {"{\"hand\": {\"m_per_u\": 2}}", 1, "hand.m_per_u"},
      {"{\"controller\": {\"path_u\": [[0, 0],\n[1e9, 0]]}}", 2, "controller.path_u[1][0]"},
      {"{\"controller\": {\"loop\": 1}}", 1, "controller.loop"},
  };
  for (const Case& c : cases) {
    const InputError e = error_of(c.text);
    EXPECT_EQ(e.file(), "c.json") << c.text;
    EXPECT_EQ(e.line(), c.line) << c.text;
    EXPECT_EQ(e.field(), c.field) << c.text;
  }
}

TEST(Config, EveryDefaultLiesInsideItsDocumentedRange) {
  // validate_params checks every field against its range: the defaults pass,
  // and a value just outside a bound is refused, never clamped
  ModelParams p = default_params(GameVersion::kModified);
  p.negotiation.kd_ct_per_s = ranges::kControllerKd_per_s.hi * 1.01;
  EXPECT_THROW(validate_params(p, "x"), InputError);
  p = default_params(GameVersion::kModified);
  p.board.ball_start_u = {39.0, 0.0};  // the ball (radius 1.5) sticks out of the 80 u board
  try {
    validate_params(p, "x");
    ADD_FAILURE() << "a ball outside the board was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "board.ball_start_u");
  }
}

TEST(Config, DefaultsOfBothVersionsAreValid) {
  EXPECT_NO_THROW(validate_params(default_params(GameVersion::kOriginal), "defaults"));
  EXPECT_NO_THROW(validate_params(default_params(GameVersion::kModified), "defaults"));
}

TEST(Config, DefaultsAreAppendixAInTheDocumentedReading) {
  const ModelParams o = default_params(GameVersion::kOriginal);
  EXPECT_NEAR(o.negotiation.kp_ct_per_s2, 0.9, 1e-12);    // 9e-7 per tick^2
  EXPECT_NEAR(o.negotiation.kd_ct_per_s, 0.9, 1e-12);     // 9e-4 per tick
  EXPECT_NEAR(o.negotiation.k_on_N_per_u, 0.36, 1e-12);   // 0.4 kg * 9e-7 per tick^2
  EXPECT_NEAR(o.negotiation.d_on_Ns_per_u, 0.62, 1e-12);  // 0.4 kg * 0.00155 per tick
  EXPECT_EQ(o.board.width_u, 40.0);
  const ModelParams m = default_params(GameVersion::kModified);
  EXPECT_NEAR(m.negotiation.kp_ct_per_s2, 5.0, 1e-12);
  EXPECT_NEAR(m.negotiation.kd_ct_per_s, 3.5, 1e-12);
  EXPECT_NEAR(m.negotiation.k_on_N_per_u, 0.5, 1e-12);
  EXPECT_NEAR(m.negotiation.d_on_Ns_per_u, 0.6, 1e-12);
  EXPECT_EQ(m.path.reach_radius_u, 3.0);  // two ball radii
}

}  // namespace
}  // namespace hb::game
