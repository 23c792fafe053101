#pragma once
// The thesis's role-exchange tables of the board game, per game and condition
// (Tables A.2 and A.3, L296-305 and L521-529): the game picks the params,
// haptics/role_exchange runs whatever params it is given. Choices the thesis
// leaves open are argued in docs/roles.md.

#include <cstdint>

#include "game/model_params.h"
#include "haptics/role_exchange.h"

namespace hb::game {

// thesis L296-305 (experiment I) and L521-529 (experiment II)
enum class GuidanceCondition : std::uint8_t {
  kNoGuidance,
  kEqualControl,
  kRoleExchange,
  kVisuoHapticCues
};

using haptics::StiffnessPair;

// thesis L298, Table A.2: NG original, CIP clamped to NIP
inline constexpr StiffnessPair kNoGuidanceOriginal{0.09, 0.0};
// thesis L300, Table A.2: EC original
inline constexpr StiffnessPair kEqualControlOriginal{0.09, 0.09};
// thesis L304, Table A.2: RE original, S1 end of the K_CN range 0.03..0.09
inline constexpr StiffnessPair kHumanDominanceOriginal{0.09, 0.03};
// thesis L304, L283: RE original, S3 (Equal Control) end
inline constexpr StiffnessPair kEqualStateOriginal{0.09, 0.09};
// thesis L523, Table A.3: EC modified
inline constexpr StiffnessPair kEqualControlModified{0.25, 0.25};
// thesis L529 footnote, Table A.3: RE/VHC S1 (Human Control), K_CN = 0.5 - K_HN
inline constexpr StiffnessPair kHumanControlModified{0.45, 0.05};
// thesis L529 footnote, Table A.3: RE/VHC S3 (Robot Control)
inline constexpr StiffnessPair kRobotControlModified{0.05, 0.45};
// project choice (docs/roles.md): the practice game of L533, no robot, S1's K_HN
inline constexpr StiffnessPair kNoGuidanceModified{0.45, 0.0};

// thesis L268: "over 90%" of the window (experiment I)
inline constexpr double kWindowFractionOriginal = 0.9;
// thesis L453: "more than 80%" of the window (experiment II)
inline constexpr double kWindowFractionModified = 0.8;
// thesis L275: S2 and S4 last 1000 ms (experiment I)
inline constexpr double kTransitionOriginal_s = 1.0;
// thesis L453: the control transition period is 750 ms (experiment II)
inline constexpr double kTransitionModified_s = 0.75;

// the thesis's params for a game and condition; throws std::invalid_argument
// for a pair the thesis does not run (VHC in the original game)
haptics::RoleParams role_params(GameVersion game, GuidanceCondition condition);

// VHC is the only condition with cues (thesis L527)
inline bool condition_has_cues(GuidanceCondition c) noexcept {
  return c == GuidanceCondition::kVisuoHapticCues;
}

}  // namespace hb::game
