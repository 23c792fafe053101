#pragma once
// The servo period: the one home of dt (thesis L308: the 1 kHz loop). It is
// no config key (docs/config.md); every per-tick constant is derived from it
// when parameters are compiled, and no params struct stores its own copy.

namespace hb::haptics {

// thesis L308: the haptic loop and the state recording run at 1 kHz
inline constexpr double kServoPeriod_s = 0.001;

}  // namespace hb::haptics
