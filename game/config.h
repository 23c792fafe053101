#pragma once
// A JSON config file that overrides model parameters by name. Keys, units and
// limits: docs/config.md. An unknown key, a wrong type or a value outside its
// limits is an InputError naming the file, the line and the key.

#include <string>

#include <nlohmann/json.hpp>

#include "game/model_params.h"

namespace hb::game {

void apply_config_file(const std::string& path, ModelParams& params);

// the same, from text already read (`path` names it in errors)
void apply_config_text(const std::string& text, const std::string& path, ModelParams& params);

class JsonInput;

// the same, from an object inside another file (a scenario's "config"):
// errors name `in`'s file, the line and `prefix`.section.key
void apply_config_json(const JsonInput& in, const nlohmann::json& doc, const std::string& prefix,
                       ModelParams& params);

// checks every parameter against its limits (defaults included); throws
// InputError naming `source` and the key
void validate_params(const ModelParams& params, const std::string& source);

}  // namespace hb::game
