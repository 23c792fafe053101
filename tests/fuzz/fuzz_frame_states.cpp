// The log reader of `render` (game/frame_state.h read_frame_states), which
// only takes a path: the input is written to a file in a tmpfs first.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "game/app/log_reader.h"
#include "game/frame_state.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = hb::fuzz::write_scratch("log.csv", hb::fuzz::as_text(data, size));
  hb::fuzz::expect_only_input_errors([&] { (void)hb::game::app::read_frame_states(path); });
  return 0;
}
