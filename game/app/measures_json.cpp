#include "game/app/measures_json.h"

#include <cmath>

namespace hb::game::app {
namespace {

nlohmann::json control_point_json(const ControlPoint& c) {
  return {{"t", c.t_s},        {"action", c.took ? "took" : "handed"}, {"x", c.ball_u.x()},
          {"z", c.ball_u.y()}, {"place", to_string(c.place)},          {"index", c.index}};
}

void add_control_points(const TrialMeasures& m, nlohmann::json& r) {
  constexpr const char* kAction[] = {"human_took_", "human_handed_"};
  constexpr Place kPlaces[] = {Place::kInPit, Place::kAtEntrance, Place::kAtExit, Place::kOutside};
  for (std::size_t a = 0; a < 2; ++a) {
    for (const Place place : kPlaces) {
      r[std::string(kAction[a]).append(to_string(place))] =
          m.control_points_by_place[a][static_cast<std::size_t>(place)];
    }
  }
  nlohmann::json points = nlohmann::json::array();
  for (int i = 0; i < m.control_point_count; ++i) {
    points.push_back(control_point_json(m.control_points[static_cast<std::size_t>(i)]));
  }
  r["control_points"] = points;
  r["control_points_dropped"] = m.control_points_dropped;
}

void flatten(const std::string& prefix, const nlohmann::json& j,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (j.is_object()) {
    for (const auto& [key, value] : j.items()) {
      flatten(prefix.empty() ? key : prefix + "." + key, value, out);
    }
    return;
  }
  if (j.is_array()) {
    std::string joined;
    for (const auto& v : j) {
      if (v.is_structured()) return;
      if (!joined.empty()) joined += ' ';
      joined += v.dump();
    }
    out.emplace_back(prefix, joined);
    return;
  }
  out.emplace_back(prefix, j.is_string() ? j.get<std::string>() : j.dump());
}

}  // namespace

void add_measures_json(const TrialMeasures& m, nlohmann::json& r) {
  r["path_length_u"] = m.path_length_u;
  r["path_deviation_u2"] = m.path_deviation_u2;
  r["route_deviation_u_s"] = m.route_deviation_u_s;
  r["itae_u_s2"] = m.itae_u_s2;
  r["itae_trial_time_u_s2"] = m.itae_trial_time_u_s2;
  r["spring_energy_N_u_s"] = m.spring_energy_N_u_s;
  r["segments"] = m.segments;
  r["faults_per_s"] = m.faults_per_s;
  r["e_h_N_u"] = m.e_h_N_u;
  r["e_c_N_u"] = m.e_c_N_u;
  r["w_h_N_u"] = m.w_h_N_u;
  r["w_c_N_u"] = m.w_c_N_u;
  r["w_total_N_u"] = m.w_total_N_u;
  r["e_h_per_s_N_u_per_s"] = m.e_h_per_s_N_u_per_s;
  r["e_c_per_s_N_u_per_s"] = m.e_c_per_s_N_u_per_s;
  r["w_h_per_s_N_u_per_s"] = m.w_h_per_s_N_u_per_s;
  r["w_c_per_s_N_u_per_s"] = m.w_c_per_s_N_u_per_s;
  r["w_total_per_s_N_u_per_s"] = m.w_total_per_s_N_u_per_s;
  r["eta_h"] = m.eta_h;
  r["eta_c"] = m.eta_c;
  r["eta_total"] = m.eta_total;
  r["exchanges_human_takeover"] = m.exchanges_human_takeover;
  r["exchanges_human_handover"] = m.exchanges_human_handover;
  add_control_points(m, r);
  r["felt_force_mean_N"] = m.felt_force_mean_N;
  r["felt_force_p95_N"] = m.felt_force_p95_N;
  r["felt_force_max_N"] = m.felt_force_max_N;
  r["disagreement_time_s"] = m.disagreement_time_s;
  r["disagreement_impulse_N_s"] = m.disagreement_impulse_N_s;
  // null where no tick could have one (a level without pits)
  r["pit_clearance_min_u"] = std::isfinite(m.pit_clearance_min_u)
                                 ? nlohmann::json(m.pit_clearance_min_u)
                                 : nlohmann::json(nullptr);
}

nlohmann::json trial_json(const TrialRecord& t) {
  nlohmann::json r;
  r["trial"] = t.trial;
  r["completion_time_s"] = t.completion_time_s;
  r["faults"] = t.faults;
  r["target_order"] = t.target_order;
  r["message"] = to_string(t.message);
  r["calibration"] = t.calibration;
  r["role_exchanges"] = t.role_exchanges;
  for (std::size_t axis = 0; axis < 2; ++axis) {
    nlohmann::json states;
    for (std::size_t st = 0; st < 4; ++st) {
      states[std::string("S").append(std::to_string(st + 1))] = t.time_in_state_s[axis][st];
    }
    r["time_in_state_s"][axis == 0 ? "x" : "z"] = states;
  }
  r["human_control_share"] = t.human_control_share;
  add_measures_json(t.measures, r);
  return r;
}

std::vector<std::pair<std::string, std::string>> csv_fields(const nlohmann::json& trial) {
  std::vector<std::pair<std::string, std::string>> out;
  flatten("", trial, out);
  return out;
}

}  // namespace hb::game::app
