#pragma once
// Bad input (files, options, configs): one exception type that names the
// file, the line and the field; main prints it as one line and exits with 2.

#include <stdexcept>
#include <string>
#include <string_view>

namespace hb::game {

// risk: a longer quote floods the terminal (a 200 MB CSV field was once
// echoed whole); a shorter one hides which value was meant
inline constexpr std::size_t kMaxQuotedChars = 60;

// `value` in single quotes for an error message, cut to kMaxQuotedChars
// with "..." and its full length when longer
// (built by appending: GCC 12 warns falsely on "'" + std::string)
inline std::string quote(std::string_view value) {
  std::string q(1, '\'');
  if (value.size() <= kMaxQuotedChars) return q.append(value).append(1, '\'');
  q.append(value.substr(0, kMaxQuotedChars)).append("...' (");
  return q.append(std::to_string(value.size())).append(" characters)");
}

class InputError : public std::runtime_error {
 public:
  // line 0 means "no line" (an option, or a file that could not be opened)
  InputError(std::string file, int line, std::string field, const std::string& reason)
      : std::runtime_error(format(file, line, field, reason)),
        file_(std::move(file)),
        line_(line),
        field_(std::move(field)),
        reason_(reason) {}

  const std::string& file() const noexcept { return file_; }
  int line() const noexcept { return line_; }
  const std::string& field() const noexcept { return field_; }
  const std::string& reason() const noexcept { return reason_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& field,
                            const std::string& reason) {
    std::string s = file;
    if (line > 0) s.append(":").append(std::to_string(line));
    // a field named by the input itself (an unknown key) may be of any length
    const std::string shown_field =
        field.size() <= kMaxQuotedChars ? field : field.substr(0, kMaxQuotedChars) + "...";
    for (const std::string* part : {&shown_field, &reason}) {
      if (part->empty()) continue;
      if (!s.empty()) s.append(": ");
      s.append(*part);
    }
    return s;
  }

  std::string file_;
  int line_;
  std::string field_;
  std::string reason_;
};

}  // namespace hb::game
