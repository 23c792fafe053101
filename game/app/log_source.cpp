#include "game/app/log_source.h"

#include <zstd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "game/app/h5_handle.h"
#include "game/app/log_csv.h"
#include "game/app/log_format.h"
#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game::app {
namespace {

struct DCtxFree {
  void operator()(ZSTD_DCtx* d) const noexcept { ZSTD_freeDCtx(d); }
};

std::string read_zstd_text(const std::string& path) {
  const std::string packed = read_text_file(path);
  const std::unique_ptr<ZSTD_DCtx, DCtxFree> d(ZSTD_createDCtx());
  std::vector<char> chunk(ZSTD_DStreamOutSize());
  std::string text;
  ZSTD_inBuffer in{packed.data(), packed.size(), 0};
  std::size_t left = 1;  // nonzero: a frame not yet complete
  for (;;) {
    ZSTD_outBuffer out{chunk.data(), chunk.size(), 0};
    left = ZSTD_decompressStream(d.get(), &out, &in);
    if (ZSTD_isError(left)) {
      throw InputError(path, 0, "", std::string("not a zstd stream: ") + ZSTD_getErrorName(left));
    }
    text.append(chunk.data(), out.pos);
    if (in.pos == in.size && out.pos < out.size) break;
  }
  if (left != 0 || packed.empty()) {
    throw InputError(path, 0, "", "truncated zstd stream (the file ends inside a frame)");
  }
  return text;
}

// one column of an .h5 log, read whole
std::vector<double> read_h5_column(hid_t file, const char* name, const std::string& path) {
  const H5Handle set(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
  const H5Handle space(set.valid() ? H5Dget_space(set.get()) : H5I_INVALID_HID, H5Sclose);
  hsize_t rows = 0;
  if (!space.valid() || H5Sget_simple_extent_ndims(space.get()) != 1 ||
      H5Sget_simple_extent_dims(space.get(), &rows, nullptr) != 1) {
    throw InputError(path, 0, name, "not a one-dimensional dataset");
  }
  std::vector<double> values(static_cast<std::size_t>(rows));
  if (rows > 0 &&
      H5Dread(set.get(), H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data()) < 0) {
    throw InputError(path, 0, name, "cannot read the dataset (corrupt file?)");
  }
  return values;
}

void append_number(std::string& text, double v) {
  char field[64];
  const auto r = std::to_chars(field, field + sizeof field, v);
  text.append(field, r.ptr);
}

// the columns of the log's own list that the file holds, in the list's order
struct H5Columns {
  std::vector<const LogColumn*> columns;
  std::vector<std::vector<double>> values;
};

H5Columns read_h5_columns(hid_t file, const std::string& path) {
  H5Columns out;
  for (const LogColumn& c : log_columns()) {
    if (H5Lexists(file, c.name, H5P_DEFAULT) <= 0) continue;
    out.columns.push_back(&c);
    out.values.push_back(read_h5_column(file, c.name, path));
    if (out.values.back().size() != out.values.front().size()) {
      throw InputError(path, 0, c.name,
                       "has " + std::to_string(out.values.back().size()) + " rows, " +
                           out.columns.front()->name + " has " +
                           std::to_string(out.values.front().size()));
    }
  }
  if (out.columns.empty()) throw InputError(path, 0, "", "no column of a log in this HDF5 file");
  return out;
}

// the CSV the writer would have printed: the same to_chars of the same
// double, an empty field where a column has no value (NaN in the file)
std::string csv_of(const H5Columns& h) {
  std::string text;
  for (const LogColumn* c : h.columns) text.append(text.empty() ? "" : ",").append(c->name);
  text += '\n';
  const std::size_t rows = h.values.front().size();
  text.reserve(text.size() + rows * h.columns.size() * 12);
  for (std::size_t r = 0; r < rows; ++r) {
    for (std::size_t i = 0; i < h.columns.size(); ++i) {
      if (i > 0) text += ',';
      const double v = h.values[i][r];
      if (!(h.columns[i]->present != nullptr && std::isnan(v))) append_number(text, v);
    }
    text += '\n';
  }
  return text;
}

// a missing or unreadable file is named as read_text_file names it
void check_readable(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path, 0, "", "not a regular file");
  }
  if (!std::ifstream(path, std::ios::binary)) {
    throw InputError(path, 0, "", std::string("cannot open: ") + std::strerror(errno));
  }
}

std::string read_h5_text(const std::string& path) {
  check_readable(path);
  silence_h5_errors();
  // a .delta.h5, or any .h5 whose datasets went through the delta filter
  register_h5_delta_filter();
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path, 0, "", "not an HDF5 file");
  const H5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw InputError(path, 0, "", "cannot open the HDF5 file (corrupt?)");
  std::string text = csv_of(read_h5_columns(file.get(), path));
  const H5RunEnd end = read_h5_run_end(file.get());
  if (!end.reason.empty()) text += end_mark_line(end.reason.c_str(), end.t_s);
  return text;
}

}  // namespace

std::string read_log_text(const std::string& path) {
  switch (log_format_of(path)) {
    case LogFormat::kCsvZst:
      return read_zstd_text(path);
    case LogFormat::kH5:
    case LogFormat::kH5Delta:
      return read_h5_text(path);
    case LogFormat::kCsv:
    case LogFormat::kUnknown:
      break;
  }
  return read_text_file(path);
}

}  // namespace hb::game::app
