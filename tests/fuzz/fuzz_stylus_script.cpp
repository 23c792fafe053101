// The stylus CSV script (game/stylus_script.h), then a few ticks of the
// scripted stylus that plays it, so that what the parser accepts is used.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "game/app/stylus_script.h"
#include "game/model_params.h"
#include "haptics/scripted_stylus.h"

namespace {

// enough ticks to cross the first samples of a short script
constexpr std::int64_t kTicks = 64;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hb::fuzz::expect_only_input_errors([&] {
    const hb::haptics::StylusScript script =
        hb::game::app::parse_stylus_script(std::string(hb::fuzz::as_text(data, size)), "fuzz.csv");
    const hb::game::ModelParams m = hb::game::default_params(hb::game::GameVersion::kModified);
    hb::haptics::ScriptedStylus stylus(script, m.hand, m.negotiation.dt_s, m.board.ball_start_u);
    for (std::int64_t tick = 0; tick < kTicks; ++tick) {
      (void)stylus.read_position_u(tick);
      stylus.write_force_N({0.5, 0.0, -0.5});
    }
  });
  return 0;
}
