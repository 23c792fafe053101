#include "game/level.h"

#include <vector>

#include <gtest/gtest.h>

#include "game/input_error.h"
#include "haptics/path_planner.h"

namespace hb::game {
namespace {

InputError error_of(const std::string& text) {
  try {
    parse_level(text, "l.json", 1);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << text;
  return InputError("", 0, "", "");
}

const std::string kOneTarget =
    R"("cylinders": [{"centre_u": [10, 10], "radius_u": 2}], "via_points": [[[5,5],[10,10],[4,4]]])";

TEST(Level, ShippedLevelsLoadAndMatchTheThesisLayouts) {
  const Level m = load_level(default_level_path(GameVersion::kModified), 1);
  EXPECT_EQ(m.width_u, 80.0);
  EXPECT_EQ(m.ball_radius_u, 1.5);
  ASSERT_EQ(m.cylinders.size(), 4u);
  EXPECT_EQ(m.pits.size(), 8u);  // two pits per cylinder
  EXPECT_EQ(m.via_points.size(), 4u);
  for (const auto& c : m.cylinders) EXPECT_TRUE(c.sensor);
  // each pit's entrance faces the centre: its middle is nearer the centre than the pit's far end
  for (const Pit& p : m.pits) {
    double far = 0.0;
    for (const auto& v : p.polygon_u) far = std::max(far, v.norm());
    EXPECT_LT(p.entrance_u.norm(), far - 10.0);
    EXPECT_LT(p.escape_u.norm(), p.entrance_u.norm());
  }
  const Level o = load_level(default_level_path(GameVersion::kOriginal), 1);
  EXPECT_EQ(o.width_u, 40.0);
  ASSERT_EQ(o.cylinders.size(), 8u);
  EXPECT_TRUE(o.pits.empty());
}

TEST(Level, RandomCylindersKeepTheirSpacingAndFollowTheSeed) {
  const Level a = load_level(default_level_path(GameVersion::kOriginal), 1);
  const Level b = load_level(default_level_path(GameVersion::kOriginal), 1);
  const Level c = load_level(default_level_path(GameVersion::kOriginal), 2);
  for (std::size_t i = 0; i < a.cylinders.size(); ++i) {
    EXPECT_EQ(a.cylinders[i].centre_u, b.cylinders[i].centre_u);
    for (std::size_t j = 0; j < i; ++j) {
      EXPECT_GE((a.cylinders[i].centre_u - a.cylinders[j].centre_u).norm(), 11.0);
    }
    EXPECT_GE(a.cylinders[i].centre_u.norm(), 9.0);
    EXPECT_LE(std::abs(a.cylinders[i].centre_u.x()), 15.0);
  }
  EXPECT_NE(a.cylinders[0].centre_u, c.cylinders[0].centre_u);
}

// whether a ball at the start of `level` can touch every cylinder, passing
// the others with `clearance_u` of room (the route planner's check)
bool every_cylinder_reachable(const Level& level, double clearance_u) {
  std::vector<player::ViewObstacle> solid;
  for (const physics::Cylinder& c : level.cylinders) solid.push_back({c.centre_u, c.radius_u});
  for (int goal = 0; goal < static_cast<int>(solid.size()); ++goal) {
    haptics::PathPlanner planner;
    planner.plan({Eigen::Vector2d(level.width_u / 2.0, level.depth_u / 2.0), level.ball_radius_u,
                  std::span(solid.data(), solid.size()), goal, clearance_u});
    if (!planner.reachable(level.ball_start_u)) return false;
  }
  return true;
}

TEST(Level, RandomLayoutsLeaveEveryCylinderReachableByTheRoute) {
  // the ball (radius 4) must be able to touch every target from the start
  // with the room the route planner keeps where there is no roomier way; a
  // draw that walls one in, or leaves it only a gap the planner will not
  // take, is drawn again. 14216512714485006984 is exp1's subject 8 (study
  // seed 1), whose target 6 the ball once reached only through 0.1 u of room
  std::vector<std::uint64_t> seeds{14216512714485006984ull};
  for (std::uint64_t seed = 1; seed <= 200; ++seed) seeds.push_back(seed);
  for (const std::uint64_t seed : seeds) {
    const Level level = load_level(default_level_path(GameVersion::kOriginal), seed);
    ASSERT_EQ(level.cylinders.size(), 8u);
    EXPECT_TRUE(every_cylinder_reachable(level, haptics::kSqueezeClearance_u)) << "seed " << seed;
  }
}

TEST(Level, ListedTargetReachableOnlyThroughANarrowGapIsRefused) {
  // target 0 in the corner behind cylinders 1 and 2 and the walls; the ways
  // in, beside cylinder 2, are 8.2 and 8.35 u wide: the 8 u ball fits, the
  // route planner's 0.2 u each side does not
  const std::string text = R"({"game": "original", "board": {"width_u": 40, "depth_u": 40},
    "ball": {"radius_u": 4},
    "cylinders": [{"centre_u": [15, 15]}, {"centre_u": [15, 5]}, {"centre_u": [3.79, 9.81]},
                  {"centre_u": [5, 15]}]})";
  // not walled in: the ball fits through both ways in
  const Eigen::Vector2d c2{3.79, 9.81};
  EXPECT_GT((c2 - Eigen::Vector2d(15, 5)).norm() - 4.0, 8.0);
  EXPECT_GT((c2 - Eigen::Vector2d(15, 15)).norm() - 4.0, 8.0);
  const InputError e = error_of(text);
  EXPECT_EQ(e.field(), "cylinders[0]");
  EXPECT_NE(std::string(e.what()).find("l.json"), std::string::npos) << e.what();
  EXPECT_NE(std::string(e.what()).find("gaps narrower than the ball plus 0.2 u each side (8.4 u)"),
            std::string::npos)
      << e.what();
}

TEST(Level, EveryOriginalSeedGivesAValidLayout) {
  // the checks added for issue 10 (ball on a cylinder, pits) hold for every draw
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    EXPECT_NO_THROW(load_level(default_level_path(GameVersion::kOriginal), seed)) << seed;
  }
  for (const char* fixed : {"/tests/scenarios/levels/modified_fixed.json",
                            "/tests/scenarios/levels/original_fixed.json"}) {
    EXPECT_NO_THROW(load_level(std::string(HB_SOURCE_DIR) + fixed, 1)) << fixed;
  }
}

TEST(Level, RandomCylindersAreDrawnOffThePits) {
  const std::string text = R"({"game": "original", "random_cylinders": {"count": 4},
    "pits": [{"polygon_u": [[-14,-14],[-2,-14],[-2,-6],[-14,-6]], "entrance_edge": 0},
             {"polygon_u": [[2,6],[14,6],[14,14],[2,14]], "entrance_edge": 0}]})";
  for (std::uint64_t seed = 1; seed <= 50; ++seed)
    EXPECT_NO_THROW(parse_level(text, "l.json", seed));
}

TEST(Level, ErrorsGiveTheLineOfTheField) {
  try {
    parse_level(
        "{\"game\": \"modified\",\n \"cylinders\": [\n {\"centre_u\": [0, 0]},\n"
        " {\"centre_u\": [1, 0]}]}",
        "l.json", 1);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "cylinders[1]");
    EXPECT_EQ(e.line(), 4);
  }
  try {
    parse_level("{\"game\": \"modified\",\n\"board\": {\"width_u\": 40,\n\"width_u\": 40}}",
                "l.json", 1);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(e.line(), 3);
    EXPECT_EQ(e.field(), "board.width_u");
  }
}

TEST(Level, PitLimitsAreThoseOfThePlayersView) {
  EXPECT_EQ(kMaxPits, player::kViewMaxPits);
  EXPECT_EQ(kMaxPitCorners, static_cast<int>(player::ViewPit{}.corners_u.size()));
}

TEST(Level, RejectsBadLevelsNamingTheField) {
  struct Case {
    std::string text;
    const char* field;
  };
  const Case cases[] = {
      {R"({"game": "modified", "cylinders": [{"centre_u": [0, 0], "radius_u": 3},
          {"centre_u": [4, 0], "radius_u": 3}], "via_points": [[[1,1],[0,0],[1,1]], [[1,1],[4,0],[1,1]]]})",
       "cylinders[1]"},
      {R"({"game": "modified", "cylinders": [{"centre_u": [39, 0], "radius_u": 2}],
          "via_points": [[[1,1],[39,0],[1,1]]]})",
       "cylinders[0]"},
      {R"({"game": "modified", )" + kOneTarget +
           R"(, "pits": [{"polygon_u": [[30,30],[50,30],[50,35]], "entrance_edge": 0}]})",
       "pits[0].polygon_u"},
      {R"({"game": "modified", )" + kOneTarget +
           R"(, "pits": [{"polygon_u": [[0,0],[5,0],[5,5]]}]})",
       "pits[0].entrance_edge"},
      {R"({"game": "modified", )" + kOneTarget +
           R"(, "pits": [{"polygon_u": [[0,0],[5,0],[5,5]], "entrance_edge": 3}]})",
       "pits[0].entrance_edge"},
      {R"({"game": "modified", "cylinders": [{"centre_u": [10, 10], "radius_u": 2}]})",
       "via_points"},
      {R"({"game": "modified", )" + kOneTarget + R"(, "order": {"first": [1]}})", "order.first"},
      {R"({"game": "modified", )" + kOneTarget + R"(, "colour": "red"})", "colour"},
      {R"({"game": "modified", "cylinders": [{"centre_u": "middle"}]})", "cylinders[0].centre_u"},
      {R"({"game": "chess", )" + kOneTarget + "}", "game"},
      // issue 10 section 5
      {R"({"game": "modified", )" + kOneTarget +
           R"(, "pits": [{"polygon_u": [[20,-20],[30,-10],[30,-20],[20,-10]], "entrance_edge": 0}]})",
       "pits[0].polygon_u"},
      {R"({"game": "modified", )" + kOneTarget +
           R"(, "pits": [{"polygon_u": [[8,8],[14,8],[14,14],[8,14]], "entrance_edge": 0}]})",
       "pits[0].polygon_u"},
      {R"({"game": "modified", )" + kOneTarget +
           R"(, "pits": [{"polygon_u": [[-1,-1],[1,-1],[1,1]], "entrance_edge": 0}]})",
       "pits[0].polygon_u"},
      {R"({"game": "modified", )" + kOneTarget + R"(, "ball": {"start_u": [9, 9]}})",
       "ball.start_u"},
      {R"({"game": "modified", )" + kOneTarget +
           R"(, "pits": [{"polygon_u": [[20,-20],[30,-20],[30,-10]], "entrance_edge": 0},
                         {"polygon_u": [[30,-10],[20,-20],[30,-20]], "entrance_edge": 1}]})",
       "pits[1].polygon_u"},
      {R"({"game": "modified", )" + kOneTarget +
           R"(, "pits": [{"polygon_u": [[20,-20],[30,-20],[30,-10]], "entrance_edge": 0},
                         {"polygon_u": [[21,-20],[31,-20],[31,-10]], "entrance_edge": 1}]})",
       "pits[1].polygon_u"},
      {R"({"game": "modified", )" + kOneTarget +
           R"(, "pits": [{"polygon_u": [[20,-20],[30,-20],[31,-15],[30,-10],[20,-10]], "entrance_edge": 0}]})",
       "pits[0].polygon_u"},
      {R"({"game": "modified", )" + kOneTarget +
           R"(, "pits": [{"polygon_u": [[20,-20],[30,-20],[22,-18],[20,-10]], "entrance_edge": 0}]})",
       "pits[0].polygon_u"},
      {R"({"game": "modified", )" + kOneTarget + R"(, "board": {"width_u": 1e999}})",
       "board.width_u"},
      {R"({"game": "modified", )" + kOneTarget + R"(, "board": {"width_u": 50, "width_u": 60}})",
       "board.width_u"},
      {R"({"game": "modified", )" + kOneTarget + R"(, "board": {"width_u": 1001}})",
       "board.width_u"},
      {R"({"game": "modified", )" + kOneTarget + R"(, "ball": {"mass_kg": 101}})", "ball.mass_kg"},
      {R"({"game": "original", "random_cylinders": {"count": 17}})", "random_cylinders.count"},
      {R"({"game": "original", "random_cylinders": {"count": 2.5}})", "random_cylinders.count"},
      {R"({"game": "original", "random_cylinders": {"radius_u": 3, "min_spacing_u": 5}})",
       "random_cylinders.min_spacing_u"},
      {R"({"game": "original", "random_cylinders": {"radius_u": 3, "margin_u": 2}})",
       "random_cylinders.margin_u"},
      {R"({"game": "original", "random_cylinders": {"radius_u": 3, "clear_of_start_u": 4}})",
       "random_cylinders.clear_of_start_u"},
      {R"({"game": "modified", )" + kOneTarget + R"(, "order": {"first": [5000000000]}})",
       "order.first[0]"},
  };
  for (const Case& c : cases) {
    const InputError e = error_of(c.text);
    EXPECT_EQ(e.file(), "l.json");
    EXPECT_EQ(e.field(), c.field) << c.text << "\n" << e.what();
  }
}

}  // namespace
}  // namespace hb::game
