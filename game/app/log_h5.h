#pragma once
// The log as HDF5 (--log PATH.h5, or PATH.delta.h5 with the delta filter
// before the shuffle): one chunked, extendible float64 dataset per column
// of the log's one list (log_csv.h log_columns), named as the CSV's header
// names it, shuffled and deflated, its unit as the attribute
// "unit"; a column whose every row holds the same double as an earlier
// column of the same unit is not stored twice: its name is a second hard
// link to the dataset of the first such column (decided as chunks are
// written: a column that parts from the one it equalled gets its own
// dataset, the chunks they shared copied raw into it).
// The run's record (the events' first line) as attributes of the file, and
// a failed run's end as "run_ended" and "run_ended_t_s".
// Rows are gathered in a preallocated chunk and written a chunk at a time.
// docs/log-format.md.

#include <memory>
#include <string>
#include <vector>

#include "game/app/log_writer.h"

namespace hb::game::app {

// rows per chunk: 64 s of play, 512 KiB of each column, so deflate sees long
// runs of the slowly changing high bytes (docs/performance.md: 5 % smaller
// than 8192 rows); all columns' rows are held in memory: 25 MB
inline constexpr std::size_t kH5ChunkRows = 65536;

// the filters each column's chunks go through (docs/log-format.md)
enum class H5Pipeline {
  // .h5: shuffle, deflate; built into every HDF5, h5py and MATLAB
  kShuffleDeflate,
  // .delta.h5: hapticboard's delta filter (h5_delta_filter.h), then shuffle
  // and deflate; other readers need the plugin (HDF5_PLUGIN_PATH)
  kDeltaShuffleDeflate,
};

// throws InputError naming `path` when it cannot be created; `chunk_rows`
// other than kH5ChunkRows is for tests (many chunks from few rows)
std::unique_ptr<LogWriter> open_h5_log(const std::string& path, const nlohmann::json& run_record,
                                       H5Pipeline pipeline = H5Pipeline::kShuffleDeflate,
                                       std::size_t chunk_rows = kH5ChunkRows);

// how an .h5 log stores a column (docs/log-format.md)
struct H5ColumnLayout {
  std::string name;
  // the earlier column whose dataset this name is a second link to; "" when
  // the dataset is the column's own
  std::string same_as;
  // the dataset's type is IEEE float64, little-endian
  bool float64 = false;
  // the dataset's filters in the order of its pipeline (HDF5's ids: 2
  // shuffle, 1 deflate, kH5DeltaFilterId) and the deflate level (0 for none)
  std::vector<int> filters;
  unsigned deflate_level = 0;
};

// the layout of each column of the log's list that the file holds, in the
// list's order; throws InputError naming the file when it is no HDF5 file
std::vector<H5ColumnLayout> read_h5_layout(const std::string& path);

}  // namespace hb::game::app
