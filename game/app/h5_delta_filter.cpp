#include "game/app/h5_delta_filter.h"

#include <bit>
#include <cstdint>
#include <cstring>

namespace hb::game::app {
namespace {

// the file's byte order, whatever the machine's
std::uint64_t load_word(const unsigned char* p) noexcept {
  std::uint64_t w = 0;
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(&w, p, sizeof w);
  } else {
    for (int b = 7; b >= 0; --b) w = (w << 8) | p[b];
  }
  return w;
}

void store_word(unsigned char* p, std::uint64_t w) noexcept {
  if constexpr (std::endian::native == std::endian::little) {
    std::memcpy(p, &w, sizeof w);
  } else {
    for (int b = 0; b < 8; ++b, w >>= 8) p[b] = static_cast<unsigned char>(w);
  }
}

void encode_previous(unsigned char* bytes, std::size_t words, bool use_xor) noexcept {
  std::uint64_t before = 0;
  for (std::size_t i = 0; i < words; ++i) {
    unsigned char* p = bytes + i * 8;
    const std::uint64_t w = load_word(p);
    store_word(p, use_xor ? w ^ before : w - before);
    before = w;
  }
}

void decode_previous(unsigned char* bytes, std::size_t words, bool use_xor) noexcept {
  std::uint64_t before = 0;
  for (std::size_t i = 0; i < words; ++i) {
    unsigned char* p = bytes + i * 8;
    const std::uint64_t d = load_word(p);
    before = use_xor ? d ^ before : d + before;
    store_word(p, before);
  }
}

// w[i-1] and w[i-2] of the original words; before the chunk 0, and the
// first word's predecessor taken as the first, so the second is predicted
// by the first
struct LinearHistory {
  std::uint64_t w1 = 0;
  std::uint64_t w2 = 0;
  std::uint64_t predicted() const noexcept { return 2 * w1 - w2; }
  void push(std::uint64_t w, bool first) noexcept {
    w2 = first ? w : w1;
    w1 = w;
  }
};

void encode_linear(unsigned char* bytes, std::size_t words) noexcept {
  LinearHistory h;
  for (std::size_t i = 0; i < words; ++i) {
    unsigned char* p = bytes + i * 8;
    const std::uint64_t w = load_word(p);
    store_word(p, w - h.predicted());
    h.push(w, i == 0);
  }
}

void decode_linear(unsigned char* bytes, std::size_t words) noexcept {
  LinearHistory h;
  for (std::size_t i = 0; i < words; ++i) {
    unsigned char* p = bytes + i * 8;
    const std::uint64_t w = load_word(p) + h.predicted();
    store_word(p, w);
    h.push(w, i == 0);
  }
}

// HDF5's filter callback: in place, the chunk keeps its size
std::size_t delta_filter(unsigned flags, std::size_t cd_nelmts, const unsigned cd_values[],
                         std::size_t nbytes, std::size_t* /*buf_size*/, void** buf) {
  const unsigned version = cd_nelmts > 0 ? cd_values[0] : kH5DeltaVersion;
  const unsigned predictor =
      cd_nelmts > 1 ? cd_values[1] : static_cast<unsigned>(H5DeltaPredictor::kPrevious);
  if (version != kH5DeltaVersion || !known_h5_delta_predictor(predictor)) return 0;
  auto* bytes = static_cast<unsigned char*>(*buf);
  const auto p = static_cast<H5DeltaPredictor>(predictor);
  if ((flags & H5Z_FLAG_REVERSE) != 0) {
    h5_delta_decode(bytes, nbytes, p);
  } else {
    h5_delta_encode(bytes, nbytes, p);
  }
  return nbytes;
}

const H5Z_class2_t kDeltaClass = {
    H5Z_CLASS_T_VERS,
    kH5DeltaFilterId,
    1,  // encoder present
    1,  // decoder present
    "hapticboard delta: 8-byte words minus their prediction (docs/log-format.md)",
    nullptr,  // can apply to any type: a bijection on any bytes
    nullptr,  // no per-dataset parameters beyond cd_values
    delta_filter,
};

}  // namespace

bool known_h5_delta_predictor(unsigned value) noexcept {
  return value >= static_cast<unsigned>(H5DeltaPredictor::kPrevious) &&
         value <= static_cast<unsigned>(H5DeltaPredictor::kLinear);
}

void h5_delta_encode(unsigned char* bytes, std::size_t nbytes, H5DeltaPredictor p) noexcept {
  const std::size_t words = nbytes / 8;
  if (p == H5DeltaPredictor::kLinear) {
    encode_linear(bytes, words);
  } else {
    encode_previous(bytes, words, p == H5DeltaPredictor::kPreviousXor);
  }
}

void h5_delta_decode(unsigned char* bytes, std::size_t nbytes, H5DeltaPredictor p) noexcept {
  const std::size_t words = nbytes / 8;
  if (p == H5DeltaPredictor::kLinear) {
    decode_linear(bytes, words);
  } else {
    decode_previous(bytes, words, p == H5DeltaPredictor::kPreviousXor);
  }
}

const H5Z_class2_t* h5_delta_filter_class() noexcept {
  return &kDeltaClass;
}

}  // namespace hb::game::app
