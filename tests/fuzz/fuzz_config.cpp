// The config JSON (game/config.h): applied over the defaults of each game,
// then validated as a run would.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "game/config.h"
#include "game/model_params.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(hb::fuzz::as_text(data, size));
  for (const auto version : {hb::game::GameVersion::kModified, hb::game::GameVersion::kOriginal}) {
    hb::fuzz::expect_only_input_errors([&] {
      hb::game::ModelParams params = hb::game::default_params(version);
      hb::game::apply_config_text(text, "fuzz-config.json", params);
      hb::game::validate_params(params, "fuzz-config.json");
    });
  }
  return 0;
}
