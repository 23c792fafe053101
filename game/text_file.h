#pragma once
// Reading whole input files, with errors that name the file.

#include <string>
#include <string_view>
#include <vector>

namespace hb::game {

// the file's bytes; throws InputError when it cannot be read
std::string read_text_file(const std::string& path);

// split on `sep`, keeping empty fields
std::vector<std::string_view> split(std::string_view s, char sep);

// without leading and trailing blanks (space, tab, CR)
std::string_view trim(std::string_view s);

// the 1-based line of byte offset `pos` in `text`
int line_of_offset(std::string_view text, std::size_t pos);

// FNV-1a, 64 bit, of `bytes` as 16 hex digits (the identity of a recorded
// level or config, and of the golden log)
std::string fnv1a64_hex(std::string_view bytes);

// a whole field as a finite double, or false
bool parse_finite(std::string_view field, double& value);

}  // namespace hb::game
