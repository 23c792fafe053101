// The scenario JSON (game/scenario.h). The runner only takes paths and plays
// what it loads, so the input is written to a tmpfs folder that also holds
// the test levels (scenarios name them as levels/...), and inputs asking for
// more than a fraction of a second of play are skipped: the fuzzer is after
// the reader, not the simulation's speed.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "fuzz_support.h"
#include "game/app/scenario.h"

namespace {

// risk: longer scenarios make each execution slower than the parser is worth
constexpr double kMaxDuration_s = 0.25;

bool too_long(std::string_view text) {
  const nlohmann::json doc = nlohmann::json::parse(text, nullptr, false);
  if (!doc.is_object() || !doc.contains("duration_s")) return false;
  const nlohmann::json& d = doc["duration_s"];
  return d.is_number() && d.get<double>() > kMaxDuration_s;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  namespace fs = std::filesystem;
  // the runner prints PASS and FAIL lines; libFuzzer reports on stderr
  if (std::freopen("/dev/null", "w", stdout) == nullptr) return 0;
  fs::create_directories(hb::fuzz::scratch_dir() / "levels");
  for (const auto& f : fs::directory_iterator(HB_SOURCE_DIR "/tests/scenarios/levels")) {
    fs::copy_file(f.path(), hb::fuzz::scratch_dir() / "levels" / f.path().filename(),
                  fs::copy_options::overwrite_existing);
  }
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text = hb::fuzz::as_text(data, size);
  if (too_long(text)) return 0;
  const std::string path = hb::fuzz::write_scratch("scenario.json", text);
  hb::fuzz::expect_only_input_errors([&] { (void)hb::game::app::run_scenarios({path}); });
  return 0;
}
