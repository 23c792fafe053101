// The level JSON (game/level.h), then what a run does with a level it
// accepted: applying it to the parameters and drawing the trial orders.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "game/config.h"
#include "game/level.h"
#include "game/model_params.h"

namespace {

constexpr std::uint64_t kSeed = 1;
// the first trials cover both directions of the circuit and a second block
constexpr int kTrials = 4;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hb::fuzz::expect_only_input_errors([&] {
    const hb::game::Level level =
        hb::game::parse_level(std::string(hb::fuzz::as_text(data, size)), "fuzz-level.json", kSeed);
    hb::game::ModelParams params = hb::game::default_params(level.version);
    hb::game::apply_level(level, params);
    hb::game::validate_params(params, "fuzz-level.json");
    for (int trial = 0; trial < kTrials; ++trial) (void)hb::game::trial_order(level, trial, kSeed);
  });
  return 0;
}
