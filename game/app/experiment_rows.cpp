#include "game/app/experiment_rows.h"

#include <algorithm>

#include "game/input_error.h"

namespace hb::game::app {
namespace {

using nlohmann::json;

json moments_json(const haptics::RunningMoments& m) {
  return {{"count", m.count}, {"mean_N", m.mean_N}, {"m2_N2", m.m2_N2}};
}

haptics::RunningMoments moments_from(const json& j, const std::string& source,
                                     const std::string& field) {
  if (!j.is_object() || !j.contains("count") || !j.contains("mean_N") || !j.contains("m2_N2") ||
      !j["count"].is_number_integer() || !j["mean_N"].is_number() || !j["m2_N2"].is_number()) {
    throw InputError(source, 0, field, "not the force statistics this program wrote");
  }
  return {j["count"].get<std::int64_t>(), j["mean_N"].get<double>(), j["m2_N2"].get<double>()};
}

// "time_in_state_s" + "x" + "S1" -> "time_in_state_x_S1_s": the unit last
std::string flat_name(const std::string& parent, const std::string& key) {
  const std::string unit = "_s";
  if (parent.size() > unit.size() && parent.compare(parent.size() - 2, 2, unit) == 0) {
    return parent.substr(0, parent.size() - 2) + "_" + key + unit;
  }
  return parent + "_" + key;
}

// the numbers of a trial, nested objects flattened; strings and arrays (the
// message, the target order) are not measures and stay in the summary
void flatten(const std::string& prefix, const json& value, Row& row) {
  for (const auto& [key, v] : value.items()) {
    const std::string name = prefix.empty() ? key : flat_name(prefix, key);
    if (v.is_object()) {
      flatten(name, v, row);
    } else if (v.is_number()) {
      row[name] = v;
    }
  }
}

std::string csv_field(const json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

// the subject's latent traits in SD of the population, by name
json traits_json(const player::SubjectTraits& t) {
  json j = json::object();
  for (int i = 0; i < player::kTraitCount; ++i) {
    const auto trait = static_cast<player::Trait>(i);
    j[player::to_string(trait)] = t.at(trait);
  }
  return j;
}

double learnt_field(const json& j, const std::string& source, const char* name, double lo,
                    double hi) {
  const std::string field = std::string("learnt.") + name;
  if (!j.contains(name) || !j[name].is_number()) {
    throw InputError(source, 0, field, "missing, or not a number");
  }
  const double v = j[name].get<double>();
  if (!(v >= lo && v <= hi)) {
    throw InputError(source, 0, field, "out of its range: " + j[name].dump());
  }
  return v;
}

}  // namespace

json player_params_json(const player::PlayerParams& p) {
  return {{"persona", player::to_string(p.persona)},
          {"traits", traits_json(p.traits)},
          {"visual_delay_s", p.visual_delay_s},
          {"haptic_delay_s", p.haptic_delay_s},
          {"prediction", p.prediction},
          {"kp_N_per_u", p.kp_N_per_u},
          {"kd_Ns_per_u", p.kd_Ns_per_u},
          {"bandwidth_Hz", p.bandwidth_Hz},
          {"noise_coefficient", p.noise_coefficient},
          {"max_force_N", p.max_force_N},
          {"cruise_fraction", p.cruise_fraction},
          {"hand_mass_kg", p.hand.mass_kg},
          {"hand_damping_Ns_per_m", p.hand.damping_Ns_per_m},
          {"pit_margin_u", p.pit_margin_u},
          {"lookahead_s", p.lookahead_s},
          {"avoid_gain_N_per_u", p.avoid_gain_N_per_u},
          {"handover_probability", p.handover_probability},
          {"takeover_probability", p.takeover_probability},
          {"aware_unexplained", p.aware_unexplained},
          {"handover_radius_u", p.handover_radius_u},
          {"relax_patience_s", p.relax_patience_s},
          {"shortcut_probability", p.shortcut_probability},
          {"corner_cut_u", p.corner_cut_u},
          {"glance_s", p.glance_s},
          {"trust_learning", p.trust_learning},
          {"fight_patience_s", p.fight_patience_s},
          {"wrong_target_probability", p.wrong_target_probability},
          {"recheck_s", p.recheck_s},
          {"lapse_rate_per_h", p.lapse_rate_per_h},
          {"route_clearance_u", p.route_clearance_u},
          {"play_seed", p.play_seed}};
}

json calibration_json(const haptics::ForceCalibration& c) {
  return {{"abs_x", moments_json(c.abs_x)},
          {"abs_z", moments_json(c.abs_z)},
          {"norm", moments_json(c.norm)},
          {"bad_samples", c.bad_samples}};
}

haptics::ForceCalibration calibration_from_json(const json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("bad_samples") || !j["bad_samples"].is_number_integer()) {
    throw InputError(source, 0, "practice", "not the force statistics this program wrote");
  }
  haptics::ForceCalibration c;
  c.abs_x = moments_from(j.value("abs_x", json()), source, "practice.abs_x");
  c.abs_z = moments_from(j.value("abs_z", json()), source, "practice.abs_z");
  c.norm = moments_from(j.value("norm", json()), source, "practice.norm");
  c.bad_samples = j["bad_samples"].get<std::int64_t>();
  return c;
}

json learnt_json(const player::Learnt& l) {
  return {
      {"trust", l.trust}, {"pace_u_per_s", l.pace_u_per_s}, {"shortcut_scale", l.shortcut_scale}};
}

json lapses_json(const player::SimulatedPlayer& player) {
  const haptics::LapseState& l = player.state().lapse;
  return {{"count", l.lapses},
          {"lapsed_s", static_cast<double>(l.lapsed_ticks) * player.model().dt_s}};
}

player::Learnt learnt_from_json(const json& j, const std::string& source) {
  if (!j.is_object()) throw InputError(source, 0, "learnt", "not what this program wrote");
  player::Learnt l;
  l.trust = learnt_field(j, source, "trust", 0.0, 1.0);
  l.pace_u_per_s = learnt_field(j, source, "pace_u_per_s", 1e-9, 1e6);
  l.shortcut_scale = learnt_field(j, source, "shortcut_scale", 0.0, 1.0);
  return l;
}

std::vector<Row> block_rows(const ParticipantPlan& plan, std::size_t block, const json& summary) {
  const Block& k = plan.blocks[block];
  std::vector<Row> rows;
  int trial = k.first_trial;
  for (const json& t : summary.at("trials")) {
    if (t.value("calibration", false) && k.phase != Phase::kPractice) continue;
    Row r;
    r["subject"] = plan.subject;
    r["design"] = to_string(plan.design);
    r["order"] = plan.order_label;
    r["condition"] = to_string(k.condition);
    r["phase"] = to_string(k.phase);
    r["trial"] = trial++;
    json measures = t;
    measures.erase("trial");
    measures.erase("calibration");
    flatten("", measures, r);
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string tidy_csv(const std::vector<Row>& rows) {
  if (rows.empty()) return "";
  std::vector<std::string> names;
  for (const auto& [key, v] : rows.front().items()) names.push_back(key);
  std::string out;
  // appended piece by piece (GCC 12 warns falsely on "," + std::string)
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ',';
    out += names[i];
  }
  out += '\n';
  for (const Row& r : rows) {
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (i > 0) out += ',';
      if (r.contains(names[i])) out += csv_field(r[names[i]]);
    }
    out += '\n';
  }
  return out;
}

}  // namespace hb::game::app
