#include "bad_case.h"

namespace hb::test {
namespace {

const char* const kRun = "run --stylus scripted:@ok.csv --duration 1 --level @l.json";

// a level of the modified game with one target at (10, 10), `extra` added
std::string modified(const std::string& extra, const std::string& ball = "") {
  return "{\"game\": \"modified\",\n"
         " \"cylinders\": [{\"centre_u\": [10, 10], \"radius_u\": 2}],\n"
         " \"via_points\": [[[5, 5], [10, 10], [4, 4]]]" +
         (ball.empty() ? "" : ",\n \"ball\": " + ball) + (extra.empty() ? "" : ",\n " + extra) +
         "}\n";
}

std::string pit(const std::string& corners, int entrance = 0) {
  return "{\"polygon_u\": " + corners + ", \"entrance_edge\": " + std::to_string(entrance) + "}";
}

// a level of the original game with random cylinders, `spec` the draw
std::string original(const std::string& spec) {
  return "{\"game\": \"original\", \"board\": {\"width_u\": 40, \"depth_u\": 40},\n"
         " \"ball\": {\"radius_u\": 4},\n \"random_cylinders\": {" +
         spec + "}}\n";
}

BadCase level(const std::string& name, const std::string& text, std::vector<std::string> expected) {
  expected.insert(expected.begin(), "l.json");
  return {"level_" + name, {{"l.json", text}}, kRun, std::move(expected)};
}

std::string many_pits(int n) {
  std::string s = "\"pits\": [";
  for (int i = 0; i < n; ++i) {
    const int x = -36 + 4 * (i % 16), z = i < 16 ? 30 : 34;
    s += (i ? ", " : "") + pit("[[" + std::to_string(x) + ", " + std::to_string(z) + "], [" +
                               std::to_string(x + 2) + ", " + std::to_string(z) + "], [" +
                               std::to_string(x + 2) + ", " + std::to_string(z + 2) + "]]");
  }
  return s + "]";
}

std::string many_cylinders(int n) {
  std::string c = "[", v = "[";
  for (int i = 0; i < n; ++i) {
    const std::string x = std::to_string(-34 + 4 * (i % 17)), z = std::to_string(30);
    c += std::string(i ? ", " : "") + "{\"centre_u\": [" + x + ", " + z + "], \"radius_u\": 1}";
    v += std::string(i ? ", " : "") + "[[" + x + ", 20], [" + x + ", " + z + "], [" + x + ", 20]]";
  }
  return "{\"game\": \"modified\", \"cylinders\": " + c + "], \"via_points\": " + v + "]}";
}

}  // namespace

std::vector<BadCase> level_cases() {
  const std::string square = "[[20, -20], [30, -20], [30, -10], [20, -10]]";
  return {
      level("bow_tie_pit",
            modified("\"pits\": [" + pit("[[20, -20], [30, -10], [30, -20], [20, -10]]") + "]"),
            {"pits[0].polygon_u", "crosses itself"}),
      level("pit_over_target",
            modified("\"pits\": [" + pit("[[8, 8], [14, 8], [14, 14], [8, 14]]") + "]"),
            {"pits[0].polygon_u", "target cylinders[0]"}),
      level("pit_over_ball_start",
            modified("\"pits\": [" + pit("[[-2, -2], [2, -2], [2, 2], [-2, 2]]") + "]"),
            {"pits[0].polygon_u", "ball's start"}),
      level("pit_touching_ball",
            modified("\"pits\": [" + pit("[[1, -5], [6, -5], [6, 5], [1, 5]]") + "]"),
            {"pits[0].polygon_u", "ball's start"}),
      level("ball_starts_in_cylinder", modified("", "{\"start_u\": [11, 10]}"),
            {"ball.start_u", "cylinders[0]"}),
      level("identical_pits", modified("\"pits\": [" + pit(square) + ", " + pit(square) + "]"),
            {"pits[1].polygon_u", "same pit as pits[0]"}),
      level("identical_pits_other_order",
            modified("\"pits\": [" + pit(square) + ", " +
                     pit("[[30, -10], [20, -10], [20, -20], [30, -20]]") + "]"),
            {"pits[1].polygon_u", "same pit"}),
      level("overlapping_pits",
            modified("\"pits\": [" + pit(square) + ", " +
                     pit("[[25, -25], [35, -25], [35, -15], [25, -15]]") + "]"),
            {"pits[1].polygon_u", "overlaps pits[0]"}),
      level("five_corner_pit",
            modified("\"pits\": [" +
                     pit("[[20, -20], [30, -20], [32, -15], [30, -10], [20, -10]]") + "]"),
            {"pits[0].polygon_u", "3 to 4 corners"}),
      level("concave_pit",
            modified("\"pits\": [" + pit("[[20, -20], [30, -20], [22, -18], [20, -10]]") + "]"),
            {"pits[0].polygon_u", "not convex"}),
      level("pit_repeated_corner",
            modified("\"pits\": [" + pit("[[20, -20], [30, -20], [30, -20], [20, -10]]") + "]"),
            {"pits[0].polygon_u", "same point"}),
      level("pit_corners_in_a_line",
            modified("\"pits\": [" + pit("[[20, -20], [25, -20], [30, -20], [25, -10]]") + "]"),
            {"pits[0].polygon_u", "on a line"}),
      level("seventeen_pits", modified(many_pits(17)), {"pits", "at most 16 pits"}),
      level("seventeen_cylinders", many_cylinders(17), {"cylinders", "at most 16 cylinders"}),
      level("entrance_edge_fraction",
            modified("\"pits\": [{\"polygon_u\": " + square + ", \"entrance_edge\": 1.5}]"),
            {"pits[0].entrance_edge", "whole number"}),
      level("entrance_edge_beyond_int",
            modified("\"pits\": [{\"polygon_u\": " + square + ", \"entrance_edge\": 5000000000}]"),
            {"pits[0].entrance_edge"}),
      level("duplicate_top_key",
            "{\"game\": \"modified\",\n \"game\": \"original\", \"cylinders\": []}",
            {":2", "game", "given twice"}),
      level("duplicate_nested_key", modified("\"board\": {\"width_u\": 80,\n \"width_u\": 60}"),
            {":5", "board.width_u", "given twice"}),
      level("number_too_large", modified("\"board\": {\"width_u\": 1e999}"),
            {":4", "board.width_u", "too large for a double"}),
      level("number_too_small", modified("", "{\"radius_u\": 1e-999}"),
            {":4", "ball.radius_u", "too small"}),
      level("board_too_wide", modified("\"board\": {\"width_u\": 1e6}"),
            {"board.width_u", "[1, 1000]"}),
      level("board_depth_zero", modified("\"board\": {\"depth_u\": 0}"), {"board.depth_u"}),
      level("ball_radius_huge", modified("", "{\"radius_u\": 1e300}"), {"ball.radius_u"}),
      level("ball_bigger_than_board",
            modified("\"board\": {\"width_u\": 20, \"depth_u\": 20}", "{\"radius_u\": 12}"),
            {"ball.radius_u", "does not fit"}),
      level("ball_mass_zero", modified("", "{\"mass_kg\": 0}"), {"ball.mass_kg"}),
      level("ball_start_far", modified("", "{\"start_u\": [1e300, 0]}"), {"ball.start_u[0]"}),
      level("cylinder_radius_zero",
            "{\"game\": \"modified\", \"cylinders\": [{\"centre_u\": [10, 10], \"radius_u\": 0}],"
            " \"via_points\": [[[5, 5], [10, 10], [4, 4]]]}",
            {"cylinders[0].radius_u"}),
      level("cylinder_far_away",
            "{\"game\": \"modified\", \"cylinders\": [{\"centre_u\": [1e9, 10]}],"
            " \"via_points\": [[[5, 5], [10, 10], [4, 4]]]}",
            {"cylinders[0].centre_u[0]"}),
      level("via_point_outside",
            "{\"game\": \"modified\", \"cylinders\": [{\"centre_u\": [10, 10]}],"
            " \"via_points\": [[[50, 5], [10, 10], [4, 4]]]}",
            {"via_points[0][0]", "outside the board"}),
      level("order_first_beyond_int", modified("\"order\": {\"first\": [1e20]}"),
            {"order.first[0]"}),
      level("order_trials_empty", modified("\"order\": {\"trials\": []}"), {"order.trials"}),
      // the target behind cylinders whose gaps fit the ball but not the route
      level("target_behind_narrow_gap",
            "{\"game\": \"original\", \"board\": {\"width_u\": 40, \"depth_u\": 40},\n"
            " \"ball\": {\"radius_u\": 4},\n \"cylinders\": [{\"centre_u\": [15, 15]}, "
            "{\"centre_u\": [15, 5]},\n {\"centre_u\": [3.79, 9.81]}, {\"centre_u\": [5, 15]}]}\n",
            {"cylinders[0]", "gaps narrower than the ball"}),
      level("random_count_huge", original("\"count\": 1e20"), {"random_cylinders.count"}),
      level("random_count_fraction", original("\"count\": 2.5"), {"random_cylinders.count"}),
      level("random_count_seventeen", original("\"count\": 17"),
            {"random_cylinders.count", "[1, 16]"}),
      level("random_spacing_below_diameter", original("\"radius_u\": 2, \"min_spacing_u\": 3"),
            {"random_cylinders.min_spacing_u", "overlap"}),
      level("random_margin_below_radius", original("\"radius_u\": 2, \"margin_u\": 1"),
            {"random_cylinders.margin_u"}),
      level("random_margin_fills_board", original("\"margin_u\": 25"),
            {"random_cylinders.margin_u", "no room"}),
      level("random_clear_below_ball", original("\"radius_u\": 2, \"clear_of_start_u\": 5"),
            {"random_cylinders.clear_of_start_u", "inside one"}),
      level("long_game_name_is_cut",
            "{\"game\": \"" + std::string(200, 'x') + "\", \"cylinders\": []}",
            {"game", "...' (200 characters)"}),
  };
}

}  // namespace hb::test
