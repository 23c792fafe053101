#include "game/app/trial_journal.h"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game::app {

TrialJournal::TrialJournal(std::string path) : path_(std::move(path)) {
  file_ = std::fopen(path_.c_str(), "ab");
  if (file_ == nullptr) {
    throw InputError(path_, 0, "", std::string("cannot create: ") + std::strerror(errno));
  }
}

TrialJournal::~TrialJournal() {
  if (file_ != nullptr) std::fclose(file_);
}

void TrialJournal::append(const nlohmann::json& line) {
  const std::string text = line.dump() + "\n";
  const bool written = std::fwrite(text.data(), 1, text.size(), file_) == text.size();
  if (!written || std::fflush(file_) != 0 || fsync(fileno(file_)) != 0) {
    throw std::runtime_error(path_ + ": cannot write: " + std::strerror(errno));
  }
}

std::vector<nlohmann::json> read_journal(const std::string& path) {
  std::vector<nlohmann::json> lines;
  if (!std::filesystem::exists(path)) return lines;
  const std::string text = read_text_file(path);
  std::size_t begin = 0;
  int number = 1;
  // a line without its newline was cut off while it was written
  for (std::size_t end = text.find('\n'); end != std::string::npos;
       begin = end + 1, end = text.find('\n', begin), ++number) {
    nlohmann::json j = nlohmann::json::parse(text.substr(begin, end - begin), nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      throw InputError(path, number, "", "not a trial this program wrote");
    }
    lines.push_back(std::move(j));
  }
  return lines;
}

}  // namespace hb::game::app
