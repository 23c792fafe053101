#include "game/app/log_h5.h"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <vector>

#include "game/app/h5_handle.h"
#include "game/app/log_csv.h"
#include "game/input_error.h"

namespace hb::game::app {

bool write_h5_string_attribute(hid_t object, const char* name, const std::string& value) {
  const H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  const H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  if (!type.valid() || !space.valid() || H5Tset_size(type.get(), H5T_VARIABLE) < 0 ||
      H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
    return false;
  }
  const H5Handle attr(H5Acreate2(object, name, type.get(), space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      H5Aclose);
  const char* text = value.c_str();
  return attr.valid() && H5Awrite(attr.get(), type.get(), &text) >= 0;
}

bool write_h5_number_attribute(hid_t object, const char* name, hid_t type, const void* value) {
  const H5Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const H5Handle attr(H5Acreate2(object, name, type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                      H5Aclose);
  return attr.valid() && H5Awrite(attr.get(), type, value) >= 0;
}

namespace {

std::string read_string_attribute(hid_t object, const char* name) {
  if (H5Aexists(object, name) <= 0) return "";
  const H5Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  const H5Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  // the cset as written: HDF5 converts no string between csets
  if (!attr.valid() || !type.valid() || H5Tset_size(type.get(), H5T_VARIABLE) < 0 ||
      H5Tset_cset(type.get(), H5T_CSET_UTF8) < 0) {
    return "";
  }
  char* text = nullptr;
  if (H5Aread(attr.get(), type.get(), &text) < 0 || text == nullptr) return "";
  std::string value(text);
  H5free_memory(text);
  return value;
}

double read_double_attribute(hid_t object, const char* name) {
  double v = 0.0;
  if (H5Aexists(object, name) <= 0) return v;
  const H5Handle attr(H5Aopen(object, name, H5P_DEFAULT), H5Aclose);
  if (!attr.valid() || H5Aread(attr.get(), H5T_NATIVE_DOUBLE, &v) < 0) return 0.0;
  return v;
}

}  // namespace

H5RunEnd read_h5_run_end(hid_t file) {
  return {read_string_attribute(file, kRunEndedAttribute),
          read_double_attribute(file, kRunEndedAtAttribute)};
}

namespace {

// rows per chunk: 64 KiB of each column, twice deflate's 32 KiB window, and
// about 8 s of play held in memory (49 columns: 3.2 MB)
constexpr std::size_t kChunkRows = 8192;
// deflate is the compressor every HDF5 build (and MATLAB, h5py) has; the
// level is the size/time trade measured in docs/performance.md
constexpr unsigned kDeflateLevel = 4;

// the value of column `c` the file holds: NaN where the CSV field is empty
double stored_value(const LogColumn& c, const Sample& s) noexcept {
  if (c.present != nullptr && !c.present(s)) return std::numeric_limits<double>::quiet_NaN();
  return c.value(s);
}

H5Handle create_column(hid_t file, const LogColumn& c) {
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = kChunkRows;
  const H5Handle space(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
  const H5Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  if (H5Pset_chunk(props.get(), 1, &chunk) < 0 || H5Pset_shuffle(props.get()) < 0 ||
      H5Pset_deflate(props.get(), kDeflateLevel) < 0) {
    return {};
  }
  H5Handle set(
      H5Dcreate2(file, c.name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, props.get(), H5P_DEFAULT),
      H5Dclose);
  if (!set.valid() || !write_h5_string_attribute(set.get(), "unit", c.unit)) return {};
  return set;
}

// one attribute of the file per field of the run's record ("t" and "type"
// say only that it is the record)
bool write_record(hid_t file, const nlohmann::json& record) {
  bool ok = true;
  for (const auto& [key, value] : record.items()) {
    if (key == "t" || key == "type") continue;
    const char* name = key.c_str();
    if (value.is_string()) {
      ok &= write_h5_string_attribute(file, name, value.get<std::string>());
    } else if (value.is_number_unsigned()) {
      const auto v = value.get<std::uint64_t>();
      ok &= write_h5_number_attribute(file, name, H5T_NATIVE_UINT64, &v);
    } else if (value.is_number_integer()) {
      const auto v = value.get<std::int64_t>();
      ok &= write_h5_number_attribute(file, name, H5T_NATIVE_INT64, &v);
    } else if (value.is_number()) {
      const auto v = value.get<double>();
      ok &= write_h5_number_attribute(file, name, H5T_NATIVE_DOUBLE, &v);
    } else {
      ok &= write_h5_string_attribute(file, name, value.dump());
    }
  }
  return ok;
}

class H5Log final : public LogWriter {
 public:
  H5Log(std::string path, const nlohmann::json& run_record);
  ~H5Log() override;
  H5Log(const H5Log&) = delete;
  H5Log& operator=(const H5Log&) = delete;

  void write(const Sample& s) noexcept override;
  void mark_end(const char* reason, double t_s) override;
  void commit() override;

 private:
  void write_chunk() noexcept;
  // removes the temporary file, then throws naming the log and `what`
  [[noreturn]] void fail(const char* what);

  std::string path_;
  std::string temp_path_;
  H5Handle file_;
  std::vector<H5Handle> sets_;
  // column by column, kChunkRows values each
  std::vector<double> chunk_;
  std::size_t chunk_rows_ = 0;
  hsize_t rows_written_ = 0;
  bool failed_ = false;
};

H5Log::H5Log(std::string path, const nlohmann::json& run_record)
    : path_(std::move(path)),
      temp_path_(path_ + ".part" + std::to_string(getpid())),
      chunk_(log_columns().size() * kChunkRows) {
  silence_h5_errors();
  file_ =
      H5Handle(H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file_.valid()) throw InputError(path_, 0, "", "cannot create the HDF5 file");
  for (const LogColumn& c : log_columns()) {
    sets_.push_back(create_column(file_.get(), c));
    if (!sets_.back().valid()) fail(c.name);
  }
  if (!write_h5_string_attribute(file_.get(), "columns", log_header()) ||
      !write_record(file_.get(), run_record)) {
    fail("the run's record");
  }
}

H5Log::~H5Log() {
  if (!file_.valid()) return;
  sets_.clear();
  file_.reset();
  std::remove(temp_path_.c_str());
}

void H5Log::fail(const char* what) {
  sets_.clear();
  file_.reset();
  std::remove(temp_path_.c_str());
  throw std::runtime_error(path_ + ": cannot write " + what + " to the HDF5 file");
}

void H5Log::write(const Sample& s) noexcept {
  std::size_t i = 0;
  for (const LogColumn& c : log_columns())
    chunk_[i++ * kChunkRows + chunk_rows_] = stored_value(c, s);
  if (++chunk_rows_ == kChunkRows) write_chunk();
}

// appends the chunk's rows to every column's dataset
void H5Log::write_chunk() noexcept {
  if (chunk_rows_ == 0) return;
  const hsize_t start = rows_written_, count = chunk_rows_, size = start + count;
  const H5Handle memory(H5Screate_simple(1, &count, nullptr), H5Sclose);
  for (std::size_t i = 0; i < sets_.size(); ++i) {
    const hid_t set = sets_[i].get();
    if (H5Dset_extent(set, &size) < 0) failed_ = true;
    const H5Handle space(H5Dget_space(set), H5Sclose);
    if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr) < 0 ||
        H5Dwrite(set, H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT,
                 chunk_.data() + i * kChunkRows) < 0) {
      failed_ = true;
    }
  }
  rows_written_ = size;
  chunk_rows_ = 0;
}

void H5Log::mark_end(const char* reason, double t_s) {
  if (!write_h5_string_attribute(file_.get(), kRunEndedAttribute, reason) ||
      !write_h5_number_attribute(file_.get(), kRunEndedAtAttribute, H5T_NATIVE_DOUBLE, &t_s)) {
    fail("the run's end");
  }
}

void H5Log::commit() {
  write_chunk();
  sets_.clear();
  const bool closed = H5Fclose(file_.get()) >= 0;
  file_ = H5Handle();
  if (failed_ || !closed || std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    std::remove(temp_path_.c_str());
    throw std::runtime_error(path_ + ": cannot write the HDF5 file");
  }
}

}  // namespace

std::unique_ptr<LogWriter> open_h5_log(const std::string& path, const nlohmann::json& run_record) {
  return std::make_unique<H5Log>(path, run_record);
}

}  // namespace hb::game::app
