// hapticboard's HDF5 delta filter (game/app/h5_delta_filter.h): the words it
// writes for known inputs, its round trip bit for bit over awkward bytes of
// any length, and through libhdf5 with the shuffle and deflate after it for
// one row, a partial last chunk, NaNs, -0 and infinities; a chunk of an
// encoding this reader does not know is refused, not misread.
#include <gtest/gtest.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <random>
#include <vector>

#include "game/app/h5_delta_filter.h"
#include "game/app/h5_handle.h"

namespace hb::game {
namespace {

using namespace hb::game::app;
namespace fs = std::filesystem;

using Bytes = std::vector<unsigned char>;

// little-endian, as the filter reads a chunk
Bytes bytes_of_words(const std::vector<std::uint64_t>& words) {
  Bytes out;
  for (std::uint64_t w : words) {
    for (int b = 0; b < 8; ++b, w >>= 8) out.push_back(static_cast<unsigned char>(w));
  }
  return out;
}

std::vector<std::uint64_t> words_of(const Bytes& bytes) {
  std::vector<std::uint64_t> out(bytes.size() / 8, 0);
  for (std::size_t i = 0; i < out.size(); ++i) {
    for (int b = 7; b >= 0; --b)
      out[i] = (out[i] << 8) | bytes[i * 8 + static_cast<std::size_t>(b)];
  }
  return out;
}

std::vector<std::uint64_t> encoded(const std::vector<std::uint64_t>& words, H5DeltaPredictor p) {
  Bytes b = bytes_of_words(words);
  h5_delta_encode(b.data(), b.size(), p);
  return words_of(b);
}

constexpr std::uint64_t kMinus(std::uint64_t x) {
  return ~x + 1;
}

TEST(H5DeltaFilter, EncodesEachWordAsItsDifferenceFromThePrediction) {
  const std::vector<std::uint64_t> w = {5, 7, 4, 1};
  EXPECT_EQ(encoded(w, H5DeltaPredictor::kPrevious),
            (std::vector<std::uint64_t>{5, 2, kMinus(3), kMinus(3)}));
  EXPECT_EQ(encoded(w, H5DeltaPredictor::kPreviousXor),
            (std::vector<std::uint64_t>{5, 5 ^ 7, 7 ^ 4, 4 ^ 1}));
  // predictions 0, 5 (the first word again), 2*7-5 = 9, 2*4-7 = 1
  EXPECT_EQ(encoded(w, H5DeltaPredictor::kLinear),
            (std::vector<std::uint64_t>{5, 2, kMinus(5), 0}));
}

TEST(H5DeltaFilter, WrapsAroundInsteadOfOverflowing) {
  const std::vector<std::uint64_t> w = {~0ull, 0, ~0ull};
  EXPECT_EQ(encoded(w, H5DeltaPredictor::kPrevious), (std::vector<std::uint64_t>{~0ull, 1, ~0ull}));
}

// words whose doubles are the awkward ones: NaNs of several payloads (and a
// signalling one), -0, infinities, the smallest subnormal, the largest double
std::vector<std::uint64_t> awkward_words() {
  const double values[] = {0.0,
                           -0.0,
                           std::numeric_limits<double>::quiet_NaN(),
                           -std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(),
                           -std::numeric_limits<double>::infinity(),
                           std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::max(),
                           1.0 / 3.0,
                           -2e-17};
  std::vector<std::uint64_t> out;
  for (double v : values) out.push_back(std::bit_cast<std::uint64_t>(v));
  out.push_back(0x7FF0000000000001ull);  // a signalling NaN
  out.push_back(0xFFF8DEADBEEF0001ull);  // a NaN with a payload
  return out;
}

constexpr H5DeltaPredictor kPredictors[] = {
    H5DeltaPredictor::kPrevious, H5DeltaPredictor::kPreviousXor, H5DeltaPredictor::kLinear};

TEST(H5DeltaFilter, DecodesEveryPredictorBackBitForBitAtAnyLength) {
  std::mt19937_64 random(12);
  // random words, then the awkward ones, then bytes that are no whole word
  Bytes source = bytes_of_words(awkward_words());
  for (int i = 0; i < 8003; ++i) source.push_back(static_cast<unsigned char>(random()));
  for (std::size_t n : std::vector<std::size_t>{0, 1, 7, 8, 9, 16, 95, 96, 97, 8003 + 96}) {
    for (H5DeltaPredictor p : kPredictors) {
      Bytes b(source.begin(), source.begin() + static_cast<std::ptrdiff_t>(n));
      h5_delta_encode(b.data(), b.size(), p);
      // the bytes past the last whole word are left as they are
      if (n % 8 != 0) {
        EXPECT_EQ(std::memcmp(b.data() + n / 8 * 8, source.data() + n / 8 * 8, n % 8), 0) << n;
      }
      // the first two words (0 and -0) are their own residuals; the third is not
      if (n >= 24) {
        EXPECT_NE(b, Bytes(source.begin(), source.begin() + static_cast<std::ptrdiff_t>(n))) << n;
      }
      h5_delta_decode(b.data(), b.size(), p);
      EXPECT_EQ(b, Bytes(source.begin(), source.begin() + static_cast<std::ptrdiff_t>(n)))
          << "n " << n << " predictor " << static_cast<unsigned>(p);
    }
  }
}

// the filter as libhdf5 calls it, in place on `bytes`; its result size
std::size_t call_filter(unsigned flags, const std::vector<unsigned>& cd, Bytes& bytes) {
  void* buf = bytes.data();
  std::size_t size = bytes.size();
  return h5_delta_filter_class()->filter(flags, cd.size(), cd.data(), bytes.size(), &size, &buf);
}

TEST(H5DeltaFilter, ItsClassNamesATestingRangeIdAndRefusesUnknownEncodings) {
  const H5Z_class2_t* c = h5_delta_filter_class();
  EXPECT_EQ(c->id, 305);
  EXPECT_GE(c->id, 256);
  EXPECT_LE(c->id, 511);
  EXPECT_EQ(c->version, H5Z_CLASS_T_VERS);
  const Bytes source = bytes_of_words({5, 7, 4, 1});
  Bytes b = source;
  EXPECT_EQ(call_filter(0, {1, 2}, b), source.size());
  EXPECT_EQ(words_of(b), encoded({5, 7, 4, 1}, H5DeltaPredictor::kPreviousXor));
  EXPECT_EQ(call_filter(H5Z_FLAG_REVERSE, {1, 2}, b), source.size());
  EXPECT_EQ(b, source);
  // no cd_values: version 1, the previous word subtracted
  EXPECT_EQ(call_filter(0, {}, b), source.size());
  EXPECT_EQ(words_of(b), encoded({5, 7, 4, 1}, H5DeltaPredictor::kPrevious));
  b = source;
  for (const std::vector<unsigned>& cd :
       std::vector<std::vector<unsigned>>{{2, 1}, {1, 0}, {1, 4}}) {
    EXPECT_EQ(call_filter(H5Z_FLAG_REVERSE, cd, b), 0u) << cd[0] << " " << cd[1];
    EXPECT_EQ(b, source);
  }
}

// --- through libhdf5 ---

fs::path temp_h5(const char* name) {
  return fs::temp_directory_path() /
         ("hb_h5_delta_" + std::string(name) + "_" + std::to_string(getpid()) + ".h5");
}

H5Handle delta_pipeline(hsize_t chunk_rows, const std::vector<unsigned>& cd) {
  H5Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (H5Pset_chunk(props.get(), 1, &chunk_rows) < 0 ||
      H5Pset_filter(props.get(), kH5DeltaFilterId, H5Z_FLAG_MANDATORY, cd.size(), cd.data()) < 0 ||
      H5Pset_shuffle(props.get()) < 0 || H5Pset_deflate(props.get(), 3) < 0) {
    return {};
  }
  return props;
}

// `values` written as one chunked, extendible float64 dataset "x" (a chunk
// may hold more rows than the dataset, as the log's last chunk does) through
// the delta filter (predictor `p`), the shuffle and deflate; the file's path
fs::path write_values(const char* name, const std::vector<double>& values, hsize_t chunk_rows,
                      H5DeltaPredictor p) {
  EXPECT_TRUE(register_h5_delta_filter());
  const fs::path path = temp_h5(name);
  const H5Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  const hsize_t rows = values.size(), unlimited = H5S_UNLIMITED;
  const H5Handle space(H5Screate_simple(1, &rows, &unlimited), H5Sclose);
  const H5Handle props = delta_pipeline(chunk_rows, {kH5DeltaVersion, static_cast<unsigned>(p)});
  const H5Handle set(H5Dcreate2(file.get(), "x", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                props.get(), H5P_DEFAULT),
                     H5Dclose);
  EXPECT_TRUE(set.valid());
  EXPECT_GE(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()),
            0);
  return path;
}

struct ReadBack {
  std::vector<double> values;
  hsize_t stored_bytes = 0;
  bool ok = false;
};

ReadBack read_values(const fs::path& path, std::size_t rows) {
  ReadBack r;
  r.values.assign(rows, 12345.0);
  const H5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  const H5Handle set(H5Dopen2(file.get(), "x", H5P_DEFAULT), H5Dclose);
  r.stored_bytes = H5Dget_storage_size(set.get());
  r.ok = H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, r.values.data()) >= 0;
  return r;
}

void expect_round_trip(const char* name, const std::vector<double>& values, hsize_t chunk_rows) {
  for (H5DeltaPredictor p : kPredictors) {
    const fs::path path = write_values(name, values, chunk_rows, p);
    const ReadBack r = read_values(path, values.size());
    ASSERT_TRUE(r.ok) << name;
    EXPECT_EQ(std::memcmp(r.values.data(), values.data(), values.size() * sizeof(double)), 0)
        << name << " predictor " << static_cast<unsigned>(p);
    fs::remove(path);
  }
}

std::vector<double> doubles_of(const std::vector<std::uint64_t>& words) {
  std::vector<double> out;
  for (std::uint64_t w : words) out.push_back(std::bit_cast<double>(w));
  return out;
}

TEST(H5DeltaFilter, OneRowRoundTripsThroughHdf5) {
  expect_round_trip("one_row", {-0.0}, 1000);
  expect_round_trip("one_nan", {std::numeric_limits<double>::quiet_NaN()}, 1);
}

TEST(H5DeltaFilter, APartialLastChunkRoundTripsThroughHdf5) {
  std::vector<double> v;
  for (int k = 0; k < 2500; ++k) v.push_back(std::sin(k * 0.01) / 3.0);
  expect_round_trip("partial", v, 1000);
}

TEST(H5DeltaFilter, NansMinusZeroAndInfinitiesRoundTripThroughHdf5) {
  const std::vector<double> awkward = doubles_of(awkward_words());
  std::vector<double> v = awkward;
  for (std::size_t k = 0; k < 1500; ++k)
    v.push_back(k % 3 == 0 ? -0.0 : awkward[k % awkward.size()]);
  expect_round_trip("awkward", v, 256);
}

TEST(H5DeltaFilter, ASmoothColumnIsStoredSmallerThanWithoutIt) {
  std::vector<double> v;
  for (int k = 0; k < 20000; ++k)
    v.push_back(0.3 * std::sin(k * 0.002) + 0.01 * std::cos(k * 0.01));
  const fs::path path = write_values("smooth", v, 8192, H5DeltaPredictor::kPrevious);
  const ReadBack with = read_values(path, v.size());
  fs::remove(path);
  // the same values through the shuffle and deflate alone
  const fs::path plain = temp_h5("smooth_plain");
  {
    const H5Handle file(H5Fcreate(plain.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT),
                        H5Fclose);
    const hsize_t rows = v.size(), chunk = 8192;
    const H5Handle space(H5Screate_simple(1, &rows, nullptr), H5Sclose);
    const H5Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    ASSERT_GE(H5Pset_chunk(props.get(), 1, &chunk), 0);
    ASSERT_GE(H5Pset_shuffle(props.get()), 0);
    ASSERT_GE(H5Pset_deflate(props.get(), 3), 0);
    const H5Handle set(H5Dcreate2(file.get(), "x", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                  props.get(), H5P_DEFAULT),
                       H5Dclose);
    ASSERT_GE(H5Dwrite(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), 0);
  }
  const ReadBack without = read_values(plain, v.size());
  fs::remove(plain);
  ASSERT_TRUE(with.ok && without.ok);
  EXPECT_EQ(with.values, without.values);
  EXPECT_LT(with.stored_bytes, without.stored_bytes * 9 / 10)
      << with.stored_bytes << " with the delta, " << without.stored_bytes << " without";
}

// a chunk stored raw (H5Dwrite_chunk passes no filter) in a dataset whose
// pipeline names encoding version 2: the read fails instead of giving words
// decoded the wrong way
TEST(H5DeltaFilter, AChunkOfAnUnknownVersionIsRefusedNotMisread) {
  ASSERT_TRUE(register_h5_delta_filter());
  silence_h5_errors();
  const fs::path path = temp_h5("version2");
  const hsize_t rows = 4, chunk = 4, offset = 0;
  const std::vector<double> v = {1.0, 2.0, 3.0, 4.0};
  {
    const H5Handle file(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
    const H5Handle space(H5Screate_simple(1, &rows, nullptr), H5Sclose);
    H5Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
    const unsigned cd[] = {2, 1};
    ASSERT_GE(H5Pset_chunk(props.get(), 1, &chunk), 0);
    ASSERT_GE(H5Pset_filter(props.get(), kH5DeltaFilterId, H5Z_FLAG_MANDATORY, 2, cd), 0);
    const H5Handle set(H5Dcreate2(file.get(), "x", H5T_IEEE_F64LE, space.get(), H5P_DEFAULT,
                                  props.get(), H5P_DEFAULT),
                       H5Dclose);
    ASSERT_GE(H5Dwrite_chunk(set.get(), H5P_DEFAULT, 0, &offset, sizeof(double) * 4, v.data()), 0);
  }
  EXPECT_FALSE(read_values(path, v.size()).ok);
  fs::remove(path);
}

}  // namespace
}  // namespace hb::game
