// Every key of docs/config.md reaches the run or is refused (issue 11 §1):
// a short run with the default and with a changed value must give different
// logs, or the changed value must be bad input (exit 2). The keys come from
// the documentation's table, so a key added there without a row here fails.
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "game/app/log_csv.h"
#include "game/app/run_setup.h"
#include "game/config.h"
#include "game/input_error.h"

namespace hb::game {
namespace {

using namespace hb::game::app;

// how a key is tried: the config of the default run, the config of the
// changed one, and the run both play
struct KeyCase {
  std::string base = "{}";
  std::string changed;
  // "simulated", or a force script (relative to the source tree)
  std::string stylus = "simulated";
  std::string condition = "EC";
  GameVersion game = GameVersion::kModified;
  int ticks = 3000;
  // the changed value is refused instead (exit 2)
  bool refused = false;
  // the value reaches the physics' params but no run shows it (below)
  bool physics_only = false;
};

std::string in_source(const std::string& relative) {
  return std::string(HB_SOURCE_DIR) + "/" + relative;
}

// the demo hand: rests, pushes right into the wall, then toward the far edge
const std::string kPushes = "assets/scripts/demo_force.csv";
// a hand that applies no force (written by relaxed_script)
const std::string kRelaxed = "relaxed";

std::string relaxed_script() {
  const std::string path = ::testing::TempDir() + "config_keys_relaxed.csv";
  std::ofstream(path) << "t,fx,fz\n0,0,0\n";
  return path;
}

// a mesh and a font that are not the defaults
const std::string kMesh = "assets/meshes/ball.obj";
const std::string kFont = "/usr/share/fonts/truetype/dejavu/DejaVuSans-Bold.ttf";

std::string render(const std::string& key, const std::string& path) {
  return R"({"render": {")" + key + R"(": ")" + path + R"("}})";
}

std::map<std::string, KeyCase> cases() {
  std::map<std::string, KeyCase> c;
  const auto changed = [&](const std::string& key, const std::string& json) -> KeyCase& {
    KeyCase& k = c[key];
    k.changed = json;
    return k;
  };
  changed("board.ball_radius_u", R"({"board": {"ball_radius_u": 2}})");
  changed("board.ball_mass_kg", R"({"board": {"ball_mass_kg": 0.8}})");
  // the walls, the bounce, the friction and the solver act only at a
  // contact: the controller drives the ball along z = 0 (or x = 0), clear of
  // the pits, into the wall while a relaxed hand follows
  const auto at_the_wall = [&](const std::string& key, const std::string& board,
                               const char* path = "[[60, 0]]") {
    const std::string controller = std::string(R"({"controller": {"path_u": )") + path + "}";
    KeyCase& kc = changed(key, controller + R"(, "board": {)" + board + "}}");
    kc.base = controller + "}";
    kc.stylus = kRelaxed;
    kc.ticks = 20000;
  };
  at_the_wall("board.width_u", R"("width_u": 78)");
  at_the_wall("board.depth_u", R"("depth_u": 78)", "[[0, 60]]");
  // in a pit the ball rolls along its walls and rests in a corner of two
  const char* kIntoAPit = "[[60, 30], [30, 60]]";
  at_the_wall("board.restitution", R"("restitution": 0.9)", kIntoAPit);
  at_the_wall("board.friction", R"("friction": 2)", kIntoAPit);
  at_the_wall("board.velocity_iterations", R"("velocity_iterations": 1)", kIntoAPit);
  // the position solver and the wall's thickness act only when the ball
  // sinks into a wall beyond Box2D's slop (or tunnels through a thin one);
  // no run we could make does (a ball pressed into the wall by a 1000 N/u
  // spring included), so these two are checked where the physics::Board is
  // built from, the model's board
  changed("board.position_iterations", R"({"board": {"position_iterations": 1}})").physics_only =
      true;
  changed("board.wall_thickness_u", R"({"board": {"wall_thickness_u": 0.1}})").physics_only = true;
  changed("board.ball_start_u", R"({"board": {"ball_start_u": [3, 0]}})");
  changed("tilt.gravity_m_per_s2", R"({"tilt": {"gravity_m_per_s2": 5}})");
  changed("tilt.max_tilt_rad", R"({"tilt": {"max_tilt_rad": 0.001}})");
  changed("negotiation.k_on_N_per_u", R"({"negotiation": {"k_on_N_per_u": 1}})");
  changed("negotiation.d_on_Ns_per_u", R"({"negotiation": {"d_on_Ns_per_u": 1}})");
  changed("negotiation.kp_ct_per_s2", R"({"negotiation": {"kp_ct_per_s2": 10}})");
  changed("negotiation.kd_ct_per_s", R"({"negotiation": {"kd_ct_per_s": 1}})");
  changed("stiffness.k_hn_N_per_u", R"({"stiffness": {"k_hn_N_per_u": 0.3}})");
  changed("stiffness.k_cn_N_per_u", R"({"stiffness": {"k_cn_N_per_u": 0.3}})");
  // RE takes its stiffness from the role tables: a config's is refused
  changed("stiffness.k_hn_N_per_u under RE", R"({"stiffness": {"k_hn_N_per_u": 0.3}})").refused =
      true;
  c["stiffness.k_hn_N_per_u under RE"].condition = "RE";
  // the hand model is the force-mode stylus's (a simulated player has its own)
  for (const char* k : {"mass_kg", "damping_Ns_per_m", "stiffness_N_per_m", "m_per_u"}) {
    const std::string v = std::string(k) == "mass_kg"            ? "0.6"
                          : std::string(k) == "damping_Ns_per_m" ? "8"
                          : std::string(k) == "m_per_u"          ? "0.005"
                                                                 : "50";
    KeyCase& kc =
        changed(std::string("hand.") + k, R"({"hand": {")" + std::string(k) + R"(": )" + v + "}}");
    kc.stylus = kPushes;
    kc.ticks = 8000;
    // the simulated player has its persona's own hand (m_per_u, the device
    // mapping, reaches it)
    KeyCase& sim = c[std::string("hand.") + k + " under a simulated player"];
    sim = kc;
    sim.stylus = "simulated";
    sim.ticks = 3000;
    sim.refused = std::string(k) != "m_per_u";
  }
  changed("controller.path_u", R"({"controller": {"path_u": [[10, 0]]}})");
  KeyCase& reach = changed("controller.reach_radius_u", R"({"controller": {"reach_radius_u": 8}})");
  reach.ticks = 20000;
  KeyCase& loop =
      changed("controller.loop", R"({"controller": {"path_u": [[3, 0], [0, 0]], "loop": true}})");
  loop.base = R"({"controller": {"path_u": [[3, 0], [0, 0]]}})";
  loop.ticks = 20000;
  changed("render.board_mesh", render("board_mesh", in_source(kMesh)));
  changed("render.ball_mesh", render("ball_mesh", in_source("assets/meshes/board.obj")));
  changed("render.cylinder_mesh", render("cylinder_mesh", in_source(kMesh)));
  changed("render.half_sphere_mesh", render("half_sphere_mesh", in_source(kMesh)));
  changed("render.robot_icon_mesh", render("robot_icon_mesh", in_source(kMesh)));
  changed("render.human_icon_mesh", render("human_icon_mesh", in_source(kMesh)));
  changed("render.font", render("font", kFont));
  return c;
}

// the keys of the table in docs/config.md: every `section.key` in the first
// cell of a row
std::set<std::string> documented_keys() {
  std::ifstream in(in_source("docs/config.md"));
  std::set<std::string> keys;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string cell = line.substr(1, line.find('|', 1) - 1);
    for (std::size_t a = cell.find('`'); a != std::string::npos; a = cell.find('`', a + 1)) {
      const std::size_t b = cell.find('`', a + 1);
      keys.insert(cell.substr(a + 1, b - a - 1));
      a = b;
    }
  }
  return keys;
}

struct Played {
  bool refused = false;
  std::string error;
  std::string log;
  RunSetup setup;
};

Played play(const KeyCase& k, const std::string& config) {
  RunChoices c;
  c.game = k.game;
  c.condition = k.condition;
  c.stylus = k.stylus == "simulated" ? k.stylus
             : k.stylus == kRelaxed  ? "scripted:" + relaxed_script()
                                     : "scripted:" + in_source(k.stylus);
  c.seed = 5;
  Played p;
  OwnedStylus stylus;
  try {
    p.setup = make_run_setup(c, [&](ModelParams& m) { apply_config_text(config, "k.json", m); });
    stylus = make_stylus(c, p.setup.params);
  } catch (const InputError& e) {
    p.refused = true;
    p.error = e.what();
    return p;
  }
  ServoState state(p.setup.params);
  std::ostringstream log;
  char row[2048];
  for (int i = 0; i < k.ticks; ++i) {
    const TickOutput out = play_tick(p.setup.params, state, stylus.io());
    log.write(row, static_cast<std::streamsize>(format_log_row(out.sample, row, sizeof row)));
    log << '\n';
  }
  p.log = log.str();
  return p;
}

TEST(ConfigKeys, EveryDocumentedKeyHasACase) {
  const auto all = cases();
  std::set<std::string> covered;
  for (const auto& [name, k] : all) covered.insert(name.substr(0, name.find(' ')));
  const std::set<std::string> documented = documented_keys();
  EXPECT_GE(documented.size(), 30u);
  for (const std::string& key : documented) EXPECT_TRUE(covered.count(key)) << key;
  for (const std::string& key : covered) EXPECT_TRUE(documented.count(key)) << key;
}

TEST(ConfigKeys, EveryKeyChangesTheRunOrIsRefused) {
  for (const auto& [name, k] : cases()) {
    const Played base = play(k, k.base);
    ASSERT_FALSE(base.refused) << name << ": " << base.error;
    const Played changed = play(k, k.changed);
    if (k.refused) {
      EXPECT_TRUE(changed.refused) << name << ": should be refused";
      continue;
    }
    ASSERT_FALSE(changed.refused) << name << ": " << changed.error;
    if (name.rfind("render.", 0) == 0) {
      // the picture's parts change no number of the run; they reach the
      // picture through the model (render_command.cpp's scene_context)
      EXPECT_TRUE(base.log == changed.log) << name;
      const PictureParams& a = base.setup.params.model.picture;
      const PictureParams& b = changed.setup.params.model.picture;
      EXPECT_TRUE(a.board_mesh != b.board_mesh || a.ball_mesh != b.ball_mesh ||
                  a.cylinder_mesh != b.cylinder_mesh || a.half_sphere_mesh != b.half_sphere_mesh ||
                  a.robot_icon_mesh != b.robot_icon_mesh ||
                  a.human_icon_mesh != b.human_icon_mesh || a.font != b.font)
          << name;
      continue;
    }
    if (k.physics_only) {
      const physics::BoardParams& a = base.setup.params.model.board;
      const physics::BoardParams& b = changed.setup.params.model.board;
      EXPECT_TRUE(a.position_iterations != b.position_iterations ||
                  a.wall_thickness_u != b.wall_thickness_u)
          << name;
      continue;
    }
    EXPECT_TRUE(base.log != changed.log) << name << ": changing it changes nothing";
  }
}

// the board's size and the ball's radius reach the rules, the route and the
// picture (built from the level), not only the physics
TEST(ConfigKeys, TheBoardOfAConfigReachesTheRulesAndTheLevel) {
  KeyCase k;
  const Played p = play(
      k, R"({"board": {"ball_radius_u": 2, "width_u": 78}, "controller": {"reach_radius_u": 5}})");
  ASSERT_FALSE(p.refused) << p.error;
  EXPECT_EQ(p.setup.params.rules.ball_radius_u, 2.0);
  EXPECT_EQ(p.setup.params.rules.board_half_u.x(), 39.0);
  EXPECT_EQ(p.setup.params.rules.reach_radius_u, 5.0);
  EXPECT_EQ(p.setup.level.ball_radius_u, 2.0);
  EXPECT_EQ(p.setup.level.width_u, 78.0);
  // the pits' escape points are one ball diameter outside the entrance
  for (const Pit& pit : p.setup.level.pits)
    EXPECT_NEAR((pit.escape_u - pit.entrance_u).norm(), 4.0, 1e-9);
  // without a reach radius in the config: two of the config's ball radii
  const Played d = play(k, R"({"board": {"ball_radius_u": 2}})");
  EXPECT_EQ(d.setup.params.rules.reach_radius_u, 4.0);
  EXPECT_EQ(d.setup.params.model.path.reach_radius_u, 4.0);
}

// the level's checks of the ball's start hold for the config's ball too
TEST(ConfigKeys, ABallTheConfigPutsOnACylinderOrAPitIsRefused) {
  const KeyCase k;
  EXPECT_TRUE(play(k, R"({"board": {"ball_start_u": [24, -24]}})").refused);  // a cylinder
  EXPECT_TRUE(play(k, R"({"board": {"ball_start_u": [22, -12]}})").refused);  // a pit
  const Played big = play(k, R"({"board": {"ball_radius_u": 30}})");
  EXPECT_TRUE(big.refused);
  EXPECT_NE(big.error.find("the ball starts over the level's pits"), std::string::npos)
      << big.error;
  EXPECT_FALSE(play(k, R"({"board": {"ball_start_u": [5, 0]}})").refused) << "open board";
}

}  // namespace
}  // namespace hb::game
