#pragma once
// hapticboard's HDF5 filter "delta" (id 305; docs/log-format.md): each
// 8-byte little-endian word of a chunk replaced by its difference from a
// prediction made from the words before it in the chunk, so that the
// shuffle and deflate after it in the pipeline see the few bytes a slowly
// changing double changes by instead of its whole pattern. A bijection on
// the chunk's bytes: decoding gives them back bit for bit, whatever they
// hold (NaN, -0, any type whose size is not 8: the bytes past the last
// whole word are left as they are).
// This file calls no HDF5 function, it uses HDF5's types only: the same code
// is the filter the writer and the readers register in-process (log_h5.cpp)
// and the plugin library h5py and MATLAB load through HDF5_PLUGIN_PATH
// (h5_delta_plugin.cpp), which links no libhdf5 of its own.

// hdf5.h for its types only (H5Zpublic.h alone lacks hid_t)
#include <hdf5.h>

#include <cstddef>

namespace hb::game::app {

// in HDF5's range for filters not registered with The HDF Group (256-511):
// a file's readers must know it as hapticboard's
inline constexpr H5Z_filter_t kH5DeltaFilterId = 305;

// cd_values[0]: the encoding's version, 1 for this one
inline constexpr unsigned kH5DeltaVersion = 1;

// cd_values[1]: what a word is predicted from (the words before the chunk
// count as 0, and for kLinear the word before the first as the first)
enum class H5DeltaPredictor : unsigned {
  kPrevious = 1,     // the word before, subtracted as an unsigned 64-bit integer
  kPreviousXor = 2,  // the word before, XORed
  kLinear = 3,       // 2 w[i-1] - w[i-2], subtracted
};

// a predictor that cd_values may name: 1, 2 or 3
bool known_h5_delta_predictor(unsigned value) noexcept;

// in place, over the first nbytes / 8 words of `bytes`
void h5_delta_encode(unsigned char* bytes, std::size_t nbytes, H5DeltaPredictor p) noexcept;
void h5_delta_decode(unsigned char* bytes, std::size_t nbytes, H5DeltaPredictor p) noexcept;

// the filter's class, for H5Zregister and H5PLget_plugin_info. Its
// cd_values are {version, predictor}; none means {1, kPrevious}; any other
// version or predictor fails the chunk (a newer file read by an older reader)
const H5Z_class2_t* h5_delta_filter_class() noexcept;

}  // namespace hb::game::app
