#include "haptics/cues.h"

#include <cmath>
#include <complex>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace hb::haptics {
namespace {

// a scripted role sequence: S1, S2 (750 ms), S3 (5 s), S4 (750 ms), S1
constexpr int kS2Start = 1000;
constexpr int kS3Start = kS2Start + 750;
constexpr int kS4Start = kS3Start + 5000;
constexpr int kS1Again = kS4Start + 750;
constexpr int kEnd = kS1Again + 1000;

RoleState scripted_state(int t) {
  if (t < kS2Start) return RoleState::kS1;
  if (t < kS3Start) return RoleState::kS2;
  if (t < kS4Start) return RoleState::kS3;
  if (t < kS1Again) return RoleState::kS4;
  return RoleState::kS1;
}

std::vector<CueOutput> run_cues(const CueParams& p) {
  const CueModel m = compile_cue_model(p);
  CueState s = initial_cue_state(m);
  std::vector<CueOutput> out;
  out.reserve(kEnd);
  for (int t = 0; t < kEnd; ++t) out.push_back(cue_step(m, s, scripted_state(t)));
  return out;
}

// |DFT| of cue_y over [begin, begin + n) at frequency f_Hz
double dft_magnitude(const std::vector<CueOutput>& out, int begin, int n, double f_Hz) {
  std::complex<double> sum = 0.0;
  for (int i = 0; i < n; ++i) {
    const double phase = -2.0 * std::numbers::pi * f_Hz * i * 0.001;
    sum += out[static_cast<std::size_t>(begin + i)].cue_y_N * std::polar(1.0, phase);
  }
  return std::abs(sum);
}

// the bin of the largest |DFT| among bins 1..n/2 (resolution 1000 / n Hz)
double peak_Hz(const std::vector<CueOutput>& out, int begin, int n) {
  const double resolution = 1000.0 / n;
  double best = 0.0;
  double best_f = 0.0;
  for (int k = 1; k <= n / 2; ++k) {
    const double mag = dft_magnitude(out, begin, n, k * resolution);
    if (mag > best) {
      best = mag;
      best_f = k * resolution;
    }
  }
  return best_f;
}

double y_at(const std::vector<CueOutput>& out, int t) {
  return out[static_cast<std::size_t>(t)].cue_y_N;
}

TEST(Cues, ZeroInS1AndAfterTheFadeInS4) {
  const auto out = run_cues(CueParams{});
  for (int t = 0; t < kS2Start; ++t) ASSERT_EQ(y_at(out, t), 0.0) << t;
  for (int t = kS1Again; t < kEnd; ++t) ASSERT_EQ(y_at(out, t), 0.0) << t;
  // 20 ms fade-out of the tremor, then silence for the rest of S4
  for (int t = kS4Start + 20; t < kS1Again; ++t) ASSERT_EQ(y_at(out, t), 0.0) << t;
  EXPECT_NE(y_at(out, kS4Start + 5), 0.0);
}

TEST(Cues, BuzzingPeaksAt100HzDuringS2) {
  const auto out = run_cues(CueParams{});
  // 500 samples after the fade-in: 2 Hz bins, 100 Hz is bin 50
  EXPECT_DOUBLE_EQ(peak_Hz(out, kS2Start + 100, 500), 100.0);
  // a whole number of cycles: the bin's 2|X|/n is the sine's amplitude
  EXPECT_NEAR(2.0 * dft_magnitude(out, kS2Start + 100, 500, 100.0) / 500.0, kBuzzAmplitude_N, 1e-9);
  for (int t = kS2Start; t < kS3Start; ++t) ASSERT_LE(std::abs(y_at(out, t)), kBuzzAmplitude_N);
}

TEST(Cues, TremorPeaksBetween8And12HzDuringS3) {
  for (std::uint64_t seed : {1ULL, 2ULL, 3ULL, 0x5eedULL}) {
    CueParams p;
    p.seed = seed;
    const auto out = run_cues(p);
    // 4 s after the cross-fade: 0.25 Hz bins
    const double f = peak_Hz(out, kS3Start + 100, 4000);
    EXPECT_GE(f, 8.0) << seed;
    EXPECT_LE(f, 12.0) << seed;
    // nearly all the power lies in the band (no buzz left, no harmonics)
    double in_band = 0.0;
    double total = 0.0;
    for (int k = 1; k <= 2000; ++k) {
      const double mag = dft_magnitude(out, kS3Start + 100, 4000, k * 0.25);
      total += mag * mag;
      if (k * 0.25 >= 7.5 && k * 0.25 <= 12.5) in_band += mag * mag;
    }
    EXPECT_GT(in_band / total, 0.95) << seed;
  }
}

TEST(Cues, TremorFrequencyStaysInBandVariesAndGlides) {
  const auto out = run_cues(CueParams{});
  double lo = 1e9;
  double hi = -1e9;
  // smoothstep between targets: the slope is at most 1.5 * 4 Hz / 500 ticks
  const double max_step = 1.5 * 4.0 / 500.0;
  for (int t = 1; t < kEnd; ++t) {
    const double f = out[static_cast<std::size_t>(t)].tremor_frequency_Hz;
    ASSERT_GE(f, 8.0);
    ASSERT_LE(f, 12.0);
    ASSERT_LE(std::abs(f - out[static_cast<std::size_t>(t - 1)].tremor_frequency_Hz),
              max_step + 1e-12);
    lo = std::min(lo, f);
    hi = std::max(hi, f);
  }
  EXPECT_GT(hi - lo, 1.0);
}

// phase-continuous oscillators and smoothstep fades bound the change per tick
TEST(Cues, NoClicksAtStateChanges) {
  const auto out = run_cues(CueParams{});
  const double dt = 0.001;
  const double fade = 1.5 / 20.0;
  const double bound = kBuzzAmplitude_N * (2.0 * std::numbers::pi * 100.0 * dt + fade) +
                       kTremorAmplitude_N * (2.0 * std::numbers::pi * 12.0 * dt + fade);
  for (int t = 1; t < kEnd; ++t) {
    ASSERT_LE(std::abs(y_at(out, t) - y_at(out, t - 1)), bound) << t;
  }
  // the onset of S2 starts from zero, not at full amplitude
  EXPECT_LT(std::abs(y_at(out, kS2Start)), 0.01 * kBuzzAmplitude_N);
}

TEST(Cues, SameSeedSameSequenceOtherSeedDiffers) {
  CueParams p;
  p.seed = 7;
  const auto a = run_cues(p);
  const auto b = run_cues(p);
  p.seed = 8;
  const auto c = run_cues(p);
  int differ = 0;
  for (int t = 0; t < kEnd; ++t) {
    ASSERT_EQ(y_at(a, t), y_at(b, t)) << t;
    differ += y_at(a, t) != y_at(c, t) ? 1 : 0;
  }
  EXPECT_GT(differ, 4000);
}

TEST(Cues, AmplitudesScaleTheCue) {
  CueParams p;
  p.buzz_amplitude_N = 0.0;
  p.tremor_amplitude_N = 0.0;
  const auto out = run_cues(p);
  for (int t = 0; t < kEnd; ++t) ASSERT_EQ(y_at(out, t), 0.0);
}

void expect_rejected(const CueParams& p, const std::string& field) {
  try {
    compile_cue_model(p);
    ADD_FAILURE() << "accepted bad " << field;
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(Cues, BadParamsAreRejectedNamingTheField) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  CueParams p;
  p.buzz_frequency_Hz = nan;
  expect_rejected(p, "buzz_frequency_Hz");
  p = CueParams{};
  p.buzz_frequency_Hz = 600.0;  // above the 500 Hz Nyquist limit of 1 kHz
  expect_rejected(p, "buzz_frequency_Hz");
  p = CueParams{};
  p.tremor_min_Hz = 13.0;
  expect_rejected(p, "tremor_min_Hz");
  p = CueParams{};
  p.buzz_amplitude_N = 2.0;
  expect_rejected(p, "buzz_amplitude_N");
  p = CueParams{};
  p.tremor_amplitude_N = -0.1;
  expect_rejected(p, "tremor_amplitude_N");
  p = CueParams{};
  p.fade_s = -1.0;
  expect_rejected(p, "fade_s");
  p = CueParams{};
  p.tremor_hold_s = 0.0;
  expect_rejected(p, "tremor_hold_s");
  EXPECT_NO_THROW(compile_cue_model(CueParams{}));
}

}  // namespace
}  // namespace hb::haptics
