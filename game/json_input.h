#pragma once
// Reading JSON input files (configs, levels, scenarios, events) with errors
// that name the file, the line and the field: one InputError per problem.
// Beyond what nlohmann checks, a file is refused for a key given twice in
// one object (nlohmann keeps the last silently) and for a number a double
// cannot hold (1e999, or 1e-999 that would become 0), each with its line.

#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "game/model_params.h"

namespace hb::game {

class JsonInput {
 public:
  // parses `text`; throws InputError naming `path` when it is not JSON
  JsonInput(std::string text, std::string path);

  const nlohmann::json& root() const noexcept { return root_; }
  const std::string& path() const noexcept { return path_; }

  // the line where `"key"` occurs for the n-th time (0-based), or 0
  int line_of(const std::string& key, int occurrence = 0) const;

  // the line of a field, named as errors name it ("pits[2].polygon_u",
  // "board.width_u"; "" is the root): the line of its key in an object, of
  // its value in a list; a field not in the file gives its parent's line
  int line(const std::string& field) const;

  // throws InputError(path, line, field, reason)
  [[noreturn]] void fail(const std::string& field, const std::string& reason, int line = 0) const;
  // the same at line(field)
  [[noreturn]] void fail_at(const std::string& field, const std::string& reason) const;

  // `value` must be an object whose keys are all in `allowed`
  void check_keys(const nlohmann::json& value, const std::string& field,
                  std::initializer_list<const char*> allowed) const;

  double number(const nlohmann::json& value, const std::string& field, int line) const;
  int integer(const nlohmann::json& value, const std::string& field, int line) const;
  Eigen::Vector2d vec2(const nlohmann::json& value, const std::string& field, int line) const;
  std::vector<Eigen::Vector2d> points(const nlohmann::json& value, const std::string& field,
                                      int line) const;
  std::vector<int> integers(const nlohmann::json& value, const std::string& field, int line) const;
  std::string string(const nlohmann::json& value, const std::string& field, int line) const;

  // typed reads at line(field), each value checked against its range
  double number(const nlohmann::json& value, const std::string& field, const Range& range) const;
  // a whole number in [lo, hi] (2.5, 1e20 and 5000000000 are refused, not cut)
  std::int64_t integer(const nlohmann::json& value, const std::string& field, std::int64_t lo,
                       std::int64_t hi) const;
  std::uint64_t unsigned_integer(const nlohmann::json& value, const std::string& field) const;
  Eigen::Vector2d vec2(const nlohmann::json& value, const std::string& field,
                       const Range& range) const;
  std::string string(const nlohmann::json& value, const std::string& field) const;
  bool boolean(const nlohmann::json& value, const std::string& field) const;

 private:
  void scan();

  std::string text_;
  std::string path_;
  nlohmann::json root_;
  std::map<std::string, int> lines_;
};

}  // namespace hb::game
