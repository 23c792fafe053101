#include "game/app/log_h5.h"

#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "game/app/h5_delta_filter.h"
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

bool register_h5_delta_filter() noexcept {
  static const bool registered = H5Zregister(h5_delta_filter_class()) >= 0;
  return registered;
}

namespace {

// deflate is the compressor every HDF5 build (and MATLAB, h5py) has. Level
// 3, the last of zlib's fast levels: 4 and up (lazy matching) cost about
// 1.3 us more a tick in bench_servo for 1 % less, which the tick's 5 us
// could not afford (docs/performance.md)
constexpr unsigned kDeflateLevel = 3;
// after the delta filter, level 4: the residuals leave zlib's lazy matching
// little to try, so it costs about 0.1 us a tick more than 3 (not 1.3 as on
// the .h5's raw doubles) for 2.6 % less; 6 is over the tick's 5 us
// (docs/performance.md)
constexpr unsigned kDeltaDeflateLevel = 4;
// a word predicted by the two before it (2 w[i-1] - w[i-2]), subtracted:
// 4.29 MB a minute of play against 4.85 for the word before subtracted and
// 5.64 XORed, at the same deflate level (docs/performance.md)
constexpr H5DeltaPredictor kDeltaPredictor = H5DeltaPredictor::kLinear;

// the value of column `c` the file holds: NaN where the CSV field is empty
double stored_value(const LogColumn& c, const Sample& s) noexcept {
  if (c.present != nullptr && !c.present(s)) return std::numeric_limits<double>::quiet_NaN();
  return c.value(s);
}

// no chunk cache: a chunk written whole is filtered and written by the
// H5Dwrite that hands it over (on the tick that fills it), not later at an
// eviction or at close, and no copy of it is kept
H5Handle column_access() {
  H5Handle access(H5Pcreate(H5P_DATASET_ACCESS), H5Pclose);
  if (!access.valid() || H5Pset_chunk_cache(access.get(), H5D_CHUNK_CACHE_NSLOTS_DEFAULT, 0,
                                            H5D_CHUNK_CACHE_W0_DEFAULT) < 0) {
    return {};
  }
  return access;
}

// the pipeline's filters, in their order: the delta first (its words are
// the doubles as they are), then the shuffle, then deflate
bool set_filters(hid_t props, H5Pipeline pipeline) {
  if (pipeline == H5Pipeline::kShuffleDeflate) {
    return H5Pset_shuffle(props) >= 0 && H5Pset_deflate(props, kDeflateLevel) >= 0;
  }
  const unsigned cd[] = {kH5DeltaVersion, static_cast<unsigned>(kDeltaPredictor)};
  return register_h5_delta_filter() &&
         H5Pset_filter(props, kH5DeltaFilterId, H5Z_FLAG_MANDATORY, 2, cd) >= 0 &&
         H5Pset_shuffle(props) >= 0 && H5Pset_deflate(props, kDeltaDeflateLevel) >= 0;
}

H5Handle create_column(hid_t file, const LogColumn& c, std::size_t chunk_rows,
                       H5Pipeline pipeline) {
  const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = chunk_rows;
  const H5Handle space(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
  const H5Handle props(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  const H5Handle access = column_access();
  if (!access.valid() || H5Pset_chunk(props.get(), 1, &chunk) < 0 ||
      !set_filters(props.get(), pipeline)) {
    return {};
  }
  H5Handle set(
      H5Dcreate2(file, c.name, H5T_IEEE_F64LE, space.get(), H5P_DEFAULT, props.get(), access.get()),
      H5Dclose);
  if (!set.valid() || !write_h5_string_attribute(set.get(), "unit", c.unit)) return {};
  return set;
}

// copies the stored (filtered) chunk at `offset` of `from` into `to` as it
// is: the same type, filters and chunk size, so no decompression is needed
bool copy_raw_chunk(hid_t from, hid_t to, hsize_t offset, std::vector<unsigned char>& buffer) {
  hsize_t bytes = 0;
  std::uint32_t filters = 0;
  return H5Dget_chunk_storage_size(from, &offset, &bytes) >= 0 && bytes <= buffer.size() &&
         H5Dread_chunk(from, H5P_DEFAULT, &offset, &filters, buffer.data()) >= 0 &&
         H5Dwrite_chunk(to, H5P_DEFAULT, filters, &offset, bytes, buffer.data()) >= 0;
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

// a column of the file: its own dataset, or, while every row so far equals
// an earlier column's of the same unit, none: at commit its name becomes a
// second hard link to that column's dataset
struct StoredColumn {
  explicit StoredColumn(const LogColumn* c) : column(c) {}
  const LogColumn* column;
  H5Handle set;
  // the index of the column it equals so far; kOwn once it has its dataset
  std::size_t same_as = kOwn;
  // the column it stopped equalling in the chunk being written; kOwn if none
  std::size_t parted_from = kOwn;
  static constexpr std::size_t kOwn = static_cast<std::size_t>(-1);
};

class H5Log final : public LogWriter {
 public:
  H5Log(std::string path, const nlohmann::json& run_record, H5Pipeline pipeline,
        std::size_t chunk_rows);
  ~H5Log() override;
  H5Log(const H5Log&) = delete;
  H5Log& operator=(const H5Log&) = delete;

  void write(const Sample& s) noexcept override;
  void mark_end(const char* reason, double t_s) override;
  void commit() override;

 private:
  void write_chunk() noexcept;
  void plan_columns() noexcept;
  std::size_t first_equal_earlier(std::size_t i) const noexcept;
  bool same_rows(std::size_t i, std::size_t j) const noexcept;
  void part(std::size_t i) noexcept;
  std::size_t parted_alike(std::size_t i, std::size_t j) const noexcept;
  void promote(std::size_t i) noexcept;
  void append(std::size_t i, hsize_t size) noexcept;
  void link_second_names() noexcept;
  const double* rows_of(std::size_t i) const noexcept { return chunk_.data() + i * chunk_rows_; }
  // removes the temporary file, then throws naming the log and `what`
  [[noreturn]] void fail(const char* what);

  std::string path_;
  std::string temp_path_;
  std::size_t chunk_rows_;
  H5Pipeline pipeline_;
  H5Handle file_;
  std::vector<StoredColumn> columns_;
  // column by column, chunk_rows_ values each
  std::vector<double> chunk_;
  // one stored chunk, for a column that stops equalling its earlier one
  std::vector<unsigned char> raw_chunk_;
  std::size_t filled_ = 0;
  hsize_t rows_written_ = 0;
  bool planned_ = false;
  bool failed_ = false;
};

H5Log::H5Log(std::string path, const nlohmann::json& run_record, H5Pipeline pipeline,
             std::size_t chunk_rows)
    : path_(std::move(path)),
      temp_path_(path_ + ".part" + std::to_string(getpid())),
      chunk_rows_(chunk_rows),
      pipeline_(pipeline),
      chunk_(log_columns().size() * chunk_rows),
      // deflate's worst case grows a chunk by a few bytes per 16 KiB block
      raw_chunk_(chunk_rows * sizeof(double) * 9 / 8 + 4096) {
  silence_h5_errors();
  if (pipeline_ == H5Pipeline::kDeltaShuffleDeflate && !register_h5_delta_filter()) {
    throw std::runtime_error(path_ + ": libhdf5 refused the delta filter");
  }
  file_ =
      H5Handle(H5Fcreate(temp_path_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT), H5Fclose);
  if (!file_.valid()) throw InputError(path_, 0, "", "cannot create the HDF5 file");
  for (const LogColumn& c : log_columns()) columns_.emplace_back(&c);
  if (!write_h5_string_attribute(file_.get(), "columns", log_header()) ||
      !write_record(file_.get(), run_record)) {
    fail("the run's record");
  }
}

H5Log::~H5Log() {
  if (!file_.valid()) return;
  columns_.clear();
  file_.reset();
  std::remove(temp_path_.c_str());
}

void H5Log::fail(const char* what) {
  columns_.clear();
  file_.reset();
  std::remove(temp_path_.c_str());
  throw std::runtime_error(path_ + ": cannot write " + what + " to the HDF5 file");
}

void H5Log::write(const Sample& s) noexcept {
  std::size_t i = 0;
  for (const LogColumn& c : log_columns()) chunk_[i++ * chunk_rows_ + filled_] = stored_value(c, s);
  if (++filled_ == chunk_rows_) write_chunk();
}

bool H5Log::same_rows(std::size_t i, std::size_t j) const noexcept {
  // bit for bit: -0 is not 0 in the CSV, and every NaN here is the one quiet NaN
  return std::memcmp(rows_of(i), rows_of(j), filled_ * sizeof(double)) == 0;
}

// the first earlier column with its own dataset, the same unit (a hard link
// shares the "unit" attribute) and the same rows; kOwn for none
std::size_t H5Log::first_equal_earlier(std::size_t i) const noexcept {
  if (filled_ == 0) return StoredColumn::kOwn;
  for (std::size_t j = 0; j < i; ++j) {
    const StoredColumn& c = columns_[j];
    if (c.same_as == StoredColumn::kOwn &&
        std::strcmp(c.column->unit, columns_[i].column->unit) == 0 && same_rows(i, j)) {
      return j;
    }
  }
  return StoredColumn::kOwn;
}

// on the first chunk: which columns equal an earlier one, which need their
// own dataset
void H5Log::plan_columns() noexcept {
  planned_ = true;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    StoredColumn& c = columns_[i];
    c.same_as = first_equal_earlier(i);
    if (c.same_as != StoredColumn::kOwn) continue;
    c.set = create_column(file_.get(), *c.column, chunk_rows_, pipeline_);
    if (!c.set.valid()) failed_ = true;
  }
}

// a column that stopped equalling its earlier one gets its own dataset, and
// the chunks written so far, which it shared, are copied into it
void H5Log::promote(std::size_t i) noexcept {
  StoredColumn& c = columns_[i];
  const hid_t from = columns_[c.same_as].set.get();
  c.parted_from = std::exchange(c.same_as, StoredColumn::kOwn);
  c.set = create_column(file_.get(), *c.column, chunk_rows_, pipeline_);
  const hid_t to = c.set.get();
  if (!c.set.valid() || H5Dset_extent(to, &rows_written_) < 0) {
    failed_ = true;
    return;
  }
  for (hsize_t offset = 0; offset < rows_written_; offset += chunk_rows_) {
    if (!copy_raw_chunk(from, to, offset, raw_chunk_)) failed_ = true;
  }
}

// an earlier column k that also stopped equalling j in this chunk, with the
// same rows as i: the same rows throughout, so i is k's second name; kOwn
// for none
std::size_t H5Log::parted_alike(std::size_t i, std::size_t j) const noexcept {
  for (std::size_t k = 0; k < i; ++k) {
    if (columns_[k].parted_from == j && same_rows(i, k)) return k;
  }
  return StoredColumn::kOwn;
}

// column i stopped equalling its earlier one in this chunk
void H5Log::part(std::size_t i) noexcept {
  const std::size_t k = parted_alike(i, columns_[i].same_as);
  if (k == StoredColumn::kOwn) {
    promote(i);
  } else {
    columns_[i].same_as = k;
  }
}

// the chunk's rows of column i appended to its dataset
void H5Log::append(std::size_t i, hsize_t size) noexcept {
  const hid_t set = columns_[i].set.get();
  const hsize_t start = rows_written_, count = filled_;
  const H5Handle memory(H5Screate_simple(1, &count, nullptr), H5Sclose);
  if (H5Dset_extent(set, &size) < 0) failed_ = true;
  const H5Handle space(H5Dget_space(set), H5Sclose);
  if (H5Sselect_hyperslab(space.get(), H5S_SELECT_SET, &start, nullptr, &count, nullptr) < 0 ||
      H5Dwrite(set, H5T_NATIVE_DOUBLE, memory.get(), space.get(), H5P_DEFAULT, rows_of(i)) < 0) {
    failed_ = true;
  }
}

// appends the chunk's rows to every column that has its own dataset; a
// column that stops equalling its earlier one gets its own first, or
// becomes the second name of an earlier one that parted with it. An
// earlier column (j < i) has its chunk appended before i is looked at
void H5Log::write_chunk() noexcept {
  if (filled_ == 0) return;
  if (!planned_) plan_columns();
  const hsize_t size = rows_written_ + filled_;
  for (StoredColumn& c : columns_) c.parted_from = StoredColumn::kOwn;
  for (std::size_t i = 0; i < columns_.size(); ++i) {
    const std::size_t j = columns_[i].same_as;
    if (j != StoredColumn::kOwn && !same_rows(i, j)) part(i);
    if (columns_[i].same_as == StoredColumn::kOwn && columns_[i].set.valid()) append(i, size);
  }
  rows_written_ = size;
  filled_ = 0;
}

void H5Log::link_second_names() noexcept {
  for (const StoredColumn& c : columns_) {
    if (c.same_as == StoredColumn::kOwn) continue;
    if (H5Lcreate_hard(file_.get(), columns_[c.same_as].column->name, file_.get(), c.column->name,
                       H5P_DEFAULT, H5P_DEFAULT) < 0) {
      failed_ = true;
    }
  }
}

void H5Log::mark_end(const char* reason, double t_s) {
  if (!write_h5_string_attribute(file_.get(), kRunEndedAttribute, reason) ||
      !write_h5_number_attribute(file_.get(), kRunEndedAtAttribute, H5T_NATIVE_DOUBLE, &t_s)) {
    fail("the run's end");
  }
}

void H5Log::commit() {
  write_chunk();
  // a log of no rows: every column its own (empty) dataset
  if (!planned_) plan_columns();
  link_second_names();
  columns_.clear();
  const bool closed = H5Fclose(file_.release()) >= 0;
  if (failed_ || !closed || std::rename(temp_path_.c_str(), path_.c_str()) != 0) {
    std::remove(temp_path_.c_str());
    throw std::runtime_error(path_ + ": cannot write the HDF5 file");
  }
}

}  // namespace

std::unique_ptr<LogWriter> open_h5_log(const std::string& path, const nlohmann::json& run_record,
                                       H5Pipeline pipeline, std::size_t chunk_rows) {
  return std::make_unique<H5Log>(path, run_record, pipeline, chunk_rows);
}

namespace {

struct DatasetAt {
  haddr_t address;
  bool float64;
};

DatasetAt dataset_at(hid_t set, const char* name, const std::string& path) {
  H5O_info_t info{};
  const H5Handle type(set >= 0 ? H5Dget_type(set) : H5I_INVALID_HID, H5Tclose);
  if (!type.valid() || H5Oget_info2(set, &info, H5O_INFO_BASIC) < 0) {
    throw InputError(path, 0, name, "not a dataset");
  }
  return {info.addr, H5Tequal(type.get(), H5T_IEEE_F64LE) > 0};
}

// the dataset's pipeline into `layout`: its filters' ids in order, deflate's level
void read_filters(hid_t set, H5ColumnLayout& layout) {
  const H5Handle props(H5Dget_create_plist(set), H5Pclose);
  const int n = props.valid() ? H5Pget_nfilters(props.get()) : 0;
  for (int i = 0; i < n; ++i) {
    unsigned flags = 0, cd[8] = {};
    std::size_t cd_count = 8;
    const H5Z_filter_t id = H5Pget_filter2(props.get(), static_cast<unsigned>(i), &flags, &cd_count,
                                           cd, 0, nullptr, nullptr);
    layout.filters.push_back(id);
    if (id == H5Z_FILTER_DEFLATE && cd_count > 0) layout.deflate_level = cd[0];
  }
}

}  // namespace

std::vector<H5ColumnLayout> read_h5_layout(const std::string& path) {
  silence_h5_errors();
  const H5Handle file(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), H5Fclose);
  if (!file.valid()) throw InputError(path, 0, "", "cannot open the HDF5 file");
  std::vector<H5ColumnLayout> out;
  // the columns with their own dataset so far, by the dataset's address
  std::vector<std::pair<haddr_t, const char*>> own;
  for (const LogColumn& c : log_columns()) {
    if (H5Lexists(file.get(), c.name, H5P_DEFAULT) <= 0) continue;
    const H5Handle set(H5Dopen2(file.get(), c.name, H5P_DEFAULT), H5Dclose);
    const DatasetAt d = dataset_at(set.get(), c.name, path);
    H5ColumnLayout layout{c.name, "", d.float64, {}, 0};
    read_filters(set.get(), layout);
    for (const auto& [address, name] : own) {
      if (address == d.address) layout.same_as = name;
    }
    if (layout.same_as.empty()) own.emplace_back(d.address, c.name);
    out.push_back(std::move(layout));
  }
  return out;
}

}  // namespace hb::game::app
