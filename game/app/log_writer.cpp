#include "game/app/log_writer.h"

#include "game/app/log_csv.h"
#include "game/app/log_format.h"
#include "game/app/log_h5.h"
#include "game/app/log_zst.h"

namespace hb::game::app {

std::unique_ptr<LogWriter> open_log(const std::string& path, const nlohmann::json& run_record) {
  switch (checked_log_format(path, "--log")) {
    case LogFormat::kCsvZst:
      return std::make_unique<ZstdCsvLog>(path);
    case LogFormat::kH5:
      return open_h5_log(path, run_record);
    case LogFormat::kH5Delta:
      return open_h5_log(path, run_record, H5Pipeline::kDeltaShuffleDeflate);
    case LogFormat::kCsv:
    case LogFormat::kUnknown:
      break;
  }
  return std::make_unique<CsvLog>(path);
}

}  // namespace hb::game::app
