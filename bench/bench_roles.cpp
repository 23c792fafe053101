// Per-tick cost of the role-exchange policies and the VHC cues, and the same
// tick of negotiation_step for a ratio measured in one run. One benchmark
// iteration is one servo tick. The force profile makes the FSMs cycle through
// all four states, so ramps, window pushes and events are all exercised.
// Method and figures: docs/performance.md, "Role exchange and cues".

#include <array>
#include <cstdint>

#include <benchmark/benchmark.h>

#include "game/role_tables.h"
#include "haptics/cues.h"
#include "haptics/negotiation.h"
#include "haptics/role_exchange.h"

namespace hb::haptics {
namespace {

// the thesis's tables per game and condition are the game's (game/role_tables.h)
using game::GuidanceCondition;
using game::role_params;
using GameVariant = game::GameVersion;

// 8192 ticks (a power of two, to index by mask): 2 s low, 2 s high, ...
constexpr int kProfileTicks = 8192;
// a low force below the fixed tau_L and the adaptive seed's tau_L of 0.5 N
constexpr double kLowForce_N = 0.2;
// a high force above the fixed tau_U and the adaptive seed's tau_U of 1.5 N
constexpr double kHighForce_N = 2.0;

std::array<Eigen::Vector2d, kProfileTicks> make_profile() {
  std::array<Eigen::Vector2d, kProfileTicks> f{};
  for (int t = 0; t < kProfileTicks; ++t) {
    const bool low_x = (t / 2000) % 2 == 0;
    const bool low_z = ((t + 700) / 2000) % 2 == 0;
    f[static_cast<std::size_t>(t)] = {low_x ? kLowForce_N : kHighForce_N,
                                      low_z ? -kLowForce_N : -kHighForce_N};
  }
  return f;
}

const std::array<Eigen::Vector2d, kProfileTicks>& profile() {
  static const auto f = make_profile();
  return f;
}

RoleModel model_for(GameVariant v, GuidanceCondition c, bool fixed) {
  RoleParams p = role_params(v, c);
  if (fixed) fix_thresholds(p, 0.5, 1.5);
  return compile_role_model(p);
}

void run_role(benchmark::State& bench, const RoleModel& m) {
  RolePolicyState s = initial_role_state(m);
  const auto& f = profile();
  std::size_t t = 0;
  for (auto _ : bench) {
    const RoleOutput out = role_step(m, s, RoleInput{f[t]});
    benchmark::DoNotOptimize(out);
    t = (t + 1) & (kProfileTicks - 1);
  }
}

void BM_RoleConstant(benchmark::State& bench) {
  run_role(bench, model_for(GameVariant::kModified, GuidanceCondition::kEqualControl, false));
}

void BM_RoleOriginalPerAxis(benchmark::State& bench) {
  run_role(bench, model_for(GameVariant::kOriginal, GuidanceCondition::kRoleExchange, true));
}

void BM_RoleModifiedAdaptive(benchmark::State& bench) {
  run_role(bench, model_for(GameVariant::kModified, GuidanceCondition::kRoleExchange, false));
}

// the states a modified-game FSM goes through on the profile, for the cues alone
std::array<RoleState, kProfileTicks> role_states() {
  const RoleModel m = model_for(GameVariant::kModified, GuidanceCondition::kRoleExchange, true);
  RolePolicyState s = initial_role_state(m);
  std::array<RoleState, kProfileTicks> st{};
  for (std::size_t t = 0; t < st.size(); ++t) st[t] = role_step(m, s, {profile()[t]}).state[0];
  return st;
}

void BM_Cues(benchmark::State& bench) {
  const CueModel m = compile_cue_model(CueParams{});
  CueState s = initial_cue_state(m);
  const auto states = role_states();
  std::size_t t = 0;
  for (auto _ : bench) {
    const CueOutput out = cue_step(m, s, states[t]);
    benchmark::DoNotOptimize(out);
    t = (t + 1) & (kProfileTicks - 1);
  }
}

// what VHC adds to a servo tick: the adaptive policy and the cues together
void BM_RolesAndCues(benchmark::State& bench) {
  const RoleModel rm =
      model_for(GameVariant::kModified, GuidanceCondition::kVisuoHapticCues, false);
  const CueModel cm = compile_cue_model(CueParams{});
  RolePolicyState rs = initial_role_state(rm);
  CueState cs = initial_cue_state(cm);
  const auto& f = profile();
  std::size_t t = 0;
  for (auto _ : bench) {
    const RoleOutput ro = role_step(rm, rs, RoleInput{f[t]});
    const CueOutput co = cue_step(cm, cs, ro.state[0]);
    benchmark::DoNotOptimize(ro);
    benchmark::DoNotOptimize(co);
    t = (t + 1) & (kProfileTicks - 1);
  }
}

// the reference: one negotiation tick with a moving HIP
void BM_NegotiationStep(benchmark::State& bench) {
  const NegotiationParams p;
  NegotiationState s = initial_negotiation_state({0.0, 0.0});
  NegotiationInput in;
  const auto& f = profile();
  std::size_t t = 0;
  for (auto _ : bench) {
    in.hip_u = 4.0 * f[t];
    const NegotiationOutput out = negotiation_step(p, s, in);
    benchmark::DoNotOptimize(out);
    t = (t + 1) & (kProfileTicks - 1);
  }
}

BENCHMARK(BM_NegotiationStep);
BENCHMARK(BM_RoleConstant);
BENCHMARK(BM_RoleOriginalPerAxis);
BENCHMARK(BM_RoleModifiedAdaptive);
BENCHMARK(BM_Cues);
BENCHMARK(BM_RolesAndCues);

}  // namespace
}  // namespace hb::haptics

BENCHMARK_MAIN();
