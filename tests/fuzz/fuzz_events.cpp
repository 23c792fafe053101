// The events JSONL as `render --events` reads it (game/render_command.h):
// the run record and the messages. The reader is internal to
// render_recorded_run, so the input goes through it with a fixed level and a
// log that does not exist: once the events and the run setup are read, the
// missing log ends the call with an InputError before anything is drawn.

#include <cstddef>
#include <cstdint>

#include "fuzz_support.h"
#include "game/app/render_command.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  hb::game::app::RenderChoices c;
  c.events_path = hb::fuzz::write_scratch("events.jsonl", hb::fuzz::as_text(data, size));
  c.log_path = (hb::fuzz::scratch_dir() / "no-such-log.csv").string();
  c.run.level_path = HB_SOURCE_DIR "/assets/levels/modified.json";
  c.level_given = true;
  hb::fuzz::expect_only_input_errors([&] { (void)hb::game::app::render_recorded_run(c); });
  return 0;
}
