#include "bad_case.h"

namespace hb::test {
namespace {

BadCase config(const std::string& name, const std::string& text,
               std::vector<std::string> expected) {
  expected.insert(expected.begin(), "c.json");
  return {"config_" + name,
          {{"c.json", text}},
          "run --stylus scripted:@ok.csv --duration 1 --config @c.json",
          std::move(expected)};
}

// one key of one section set to `value`
BadCase field(const std::string& name, const std::string& section, const std::string& key,
              const std::string& value, std::vector<std::string> more = {}) {
  more.insert(more.begin(), section + "." + key);
  return config(name, "{\"" + section + "\": {\"" + key + "\": " + value + "}}\n", more);
}

}  // namespace

std::vector<BadCase> config_cases() {
  return {
      // a key of any length is named in a bounded line
      config("key_100000_chars", "{\"board\": {\"" + std::string(100000, 'k') + "\": 1}}\n",
             {"board.kkkk", "unknown key"}),
      field("string_100000_chars", "board", "width_u", "\"" + std::string(100000, 'w') + "\"",
            {"expected a number"}),
      field("width_huge", "board", "width_u", "1e6", {"[1, 1000]"}),
      field("depth_zero", "board", "depth_u", "0"),
      field("ball_radius_huge", "board", "ball_radius_u", "500"),
      field("ball_mass_tiny", "board", "ball_mass_kg", "1e-9"),
      field("wall_thickness_zero", "board", "wall_thickness_u", "0"),
      field("restitution_above_one", "board", "restitution", "1.5", {"[0, 1]"}),
      field("friction_negative", "board", "friction", "-1"),
      field("friction_huge", "board", "friction", "100"),
      field("ball_start_far", "board", "ball_start_u", "[1e6, 0]", {"board.ball_start_u[0]"}),
      field("ball_start_off_board", "board", "ball_start_u", "[39, 0]", {"outside the board"}),
      field("velocity_iterations_zero", "board", "velocity_iterations", "0", {"[1, 100]"}),
      field("velocity_iterations_fraction", "board", "velocity_iterations", "2.5"),
      field("velocity_iterations_1e20", "board", "velocity_iterations", "1e20"),
      field("position_iterations_beyond_int", "board", "position_iterations", "5000000000"),
      field("position_iterations_101", "board", "position_iterations", "101"),
      field("gravity_zero", "tilt", "gravity_m_per_s2", "0"),
      field("max_tilt_beyond_right_angle", "tilt", "max_tilt_rad", "2"),
      field("max_tilt_zero", "tilt", "max_tilt_rad", "0", {"(0, 1.5]"}),
      field("k_on_zero", "negotiation", "k_on_N_per_u", "0"),
      field("k_on_huge", "negotiation", "k_on_N_per_u", "1e5"),
      field("d_on_negative", "negotiation", "d_on_Ns_per_u", "-1"),
      field("kp_unstable", "negotiation", "kp_ct_per_s2", "1e7"),
      field("kd_unstable", "negotiation", "kd_ct_per_s", "1000"),
      field("k_hn_axis_huge", "stiffness", "k_hn_N_per_u", "[1, 1000]", {"k_hn_N_per_u[1]"}),
      field("k_cn_negative", "stiffness", "k_cn_N_per_u", "-0.5"),
      field("k_hn_three_axes", "stiffness", "k_hn_N_per_u", "[1, 2, 3]", {"[x, z]"}),
      field("hand_mass_zero", "hand", "mass_kg", "0"),
      field("hand_damping_huge", "hand", "damping_Ns_per_m", "1e9"),
      field("hand_stiffness_negative", "hand", "stiffness_N_per_m", "-1"),
      field("metres_per_unit_two", "hand", "m_per_u", "2"),
      field("reach_radius_zero", "controller", "reach_radius_u", "0"),
      field("loop_not_boolean", "controller", "loop", "\"yes\"", {"true or false"}),
      field("path_point_far", "controller", "path_u", "[[1e9, 0]]", {"path_u[0][0]"}),
      field("path_not_a_list", "controller", "path_u", "\"x\""),
      field("font_empty", "render", "font", "\"\"", {"empty"}),
      field("value_quoted_short", "board", "width_u", "\"" + std::string(100, 'w') + "\"",
            {"expected a number"}),
      config("duplicate_key", "{\"board\": {\"width_u\": 40,\n \"width_u\": 50}}",
             {":2", "board.width_u", "given twice"}),
      config("duplicate_section", "{\"board\": {},\n\n \"board\": {}}",
             {":3", "board", "given twice"}),
      config("number_too_large", "{\n \"board\": {\"friction\": 1e999}}",
             {":2", "board.friction", "too large for a double"}),
      config("number_too_small", "{\"hand\": {\n \"m_per_u\": -1e-400}}",
             {":2", "hand.m_per_u", "too small"}),
      config("unknown_section", "{\"boards\": {}}", {"boards", "unknown section"}),
      config("unknown_key", "{\"board\": {\n \"widht_u\": 3}}",
             {":2", "board.widht_u", "unknown key"}),
      config("line_of_second_section_key",
             "{\"tilt\": {\"max_tilt_rad\": 0.1},\n \"board\": {\n  \"max_tilt_rad\": 0.1}}",
             {":3", "board.max_tilt_rad"}),
  };
}

}  // namespace hb::test
