#include "game/json_input.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "game/input_error.h"
#include "game/text_file.h"

namespace hb::game {

using nlohmann::json;

namespace {

// the scan met text that is not JSON (only after nlohmann gave up on a
// number it could not hold: the rest is not looked at)
struct NotJson {};

// one open object or list of the scan
struct Open {
  bool object = false;
  std::string name;
  std::size_t index = 0;
  std::string member;               // the name of the member being read
  std::map<std::string, int> keys;  // key -> its line
};

std::string element_name(const std::string& parent, std::size_t i) {
  return parent + "[" + std::to_string(i) + "]";
}

std::string member_name(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

// A pass over the text, beside nlohmann's parse: the line of every field,
// keys given twice in one object, numbers a double cannot hold. Iterative,
// so that deep nesting cannot overflow the stack.
class Scanner {
 public:
  Scanner(const std::string& text, const std::string& path, std::map<std::string, int>& lines)
      : t_(text), path_(path), lines_(lines) {}

  void run() {
    std::vector<Open> open;
    std::string name;  // the name of the value about to be read
    for (;;) {
      // a value
      space();
      lines_.emplace(name, line_);
      const char c = peek();
      if (c == '{' || c == '[') {
        ++i_;
        open.push_back({c == '{', name, 0, "", {}});
        space();
        if (peek() == (c == '{' ? '}' : ']')) {
          ++i_;
          open.pop_back();
        } else if (c == '{') {
          name = key(open.back());
          continue;
        } else {
          name = element_name(open.back().name, 0);
          continue;
        }
      } else if (c == '"') {
        string_token();
      } else if (c == '-' || (c >= '0' && c <= '9')) {
        number(name);
      } else if (c == 't' || c == 'f' || c == 'n') {
        while (i_ < t_.size() && t_[i_] >= 'a' && t_[i_] <= 'z') ++i_;
      } else {
        throw NotJson{};
      }
      // after a value: a comma, or the end of one or more lists and objects
      for (;;) {
        space();
        if (open.empty()) return;
        Open& o = open.back();
        const char d = peek();
        if (d == ',') {
          ++i_;
          name = o.object ? key(o) : element_name(o.name, ++o.index);
          break;
        }
        if (d != (o.object ? '}' : ']')) throw NotJson{};
        ++i_;
        open.pop_back();
      }
    }
  }

 private:
  char peek() const { return i_ < t_.size() ? t_[i_] : '\0'; }

  void space() {
    while (i_ < t_.size() &&
           (t_[i_] == ' ' || t_[i_] == '\t' || t_[i_] == '\n' || t_[i_] == '\r')) {
      if (t_[i_] == '\n') ++line_;
      ++i_;
    }
  }

  // the raw token of a string, quotes included
  std::string string_token() {
    if (peek() != '"') throw NotJson{};
    const std::size_t from = i_++;
    while (i_ < t_.size() && t_[i_] != '"') i_ += t_[i_] == '\\' ? std::size_t{2} : std::size_t{1};
    if (i_ >= t_.size()) throw NotJson{};
    ++i_;
    return t_.substr(from, i_ - from);
  }

  // a member's key: a key given twice is refused at its second line
  std::string key(Open& o) {
    space();
    const int at = line_;
    const std::string raw = string_token();
    // escapes ("\u0061" is "a") decoded as nlohmann decodes them
    const std::string k = raw.find('\\') == std::string::npos ? raw.substr(1, raw.size() - 2)
                                                              : json::parse(raw).get<std::string>();
    const std::string name = member_name(o.name, k);
    if (const auto first = o.keys.find(k); first != o.keys.end()) {
      throw InputError(path_, at, name,
                       "key given twice (first at line " + std::to_string(first->second) + ")");
    }
    o.keys.emplace(k, at);
    lines_.emplace(name, at);
    space();
    if (peek() != ':') throw NotJson{};
    ++i_;
    return name;
  }

  void number(const std::string& name) {
    const std::size_t from = i_;
    while (i_ < t_.size() &&
           (std::isdigit(static_cast<unsigned char>(t_[i_])) != 0 || t_[i_] == '-' ||
            t_[i_] == '+' || t_[i_] == '.' || t_[i_] == 'e' || t_[i_] == 'E')) {
      ++i_;
    }
    const std::string token = t_.substr(from, i_ - from);
    errno = 0;
    const double v = std::strtod(token.c_str(), nullptr);
    if (errno != ERANGE) return;
    if (std::isinf(v)) {
      throw InputError(path_, line_, name,
                       "the number " + quote(token) + " is too large for a double");
    }
    if (v == 0.0) {
      throw InputError(path_, line_, name,
                       "the number " + quote(token) + " is too small for a double (it would be 0)");
    }
  }

  const std::string& t_;
  const std::string& path_;
  std::map<std::string, int>& lines_;
  std::size_t i_ = 0;
  int line_ = 1;
};

}  // namespace

JsonInput::JsonInput(std::string text, std::string path)
    : text_(std::move(text)), path_(std::move(path)) {
  bool usable = true;
  try {
    root_ = json::parse(text_);
  } catch (const json::parse_error& e) {
    fail("", "not valid JSON", line_of_offset(text_, e.byte == 0 ? 0 : e.byte - 1));
  } catch (const json::exception&) {
    // e.g. a number too large for a double (1e999): the scan names it
    usable = false;
  }
  try {
    scan();
  } catch (const NotJson&) {
    usable = false;
  }
  if (!usable) fail("", "not usable JSON");
}

void JsonInput::scan() {
  Scanner(text_, path_, lines_).run();
}

int JsonInput::line_of(const std::string& key, int occurrence) const {
  const std::string quoted = '"' + key + '"';
  std::size_t at = text_.find(quoted);
  for (int i = 0; i < occurrence && at != std::string::npos; ++i) {
    at = text_.find(quoted, at + quoted.size());
  }
  return at == std::string::npos ? 0 : line_of_offset(text_, at);
}

int JsonInput::line(const std::string& field) const {
  std::string f = field;
  for (;;) {
    if (const auto it = lines_.find(f); it != lines_.end()) return it->second;
    if (f.empty()) return 0;
    const std::size_t cut = f.find_last_of(".[");
    f.resize(cut == std::string::npos ? 0 : cut);
  }
}

void JsonInput::fail(const std::string& field, const std::string& reason, int line) const {
  throw InputError(path_, line, field, reason);
}

void JsonInput::fail_at(const std::string& field, const std::string& reason) const {
  throw InputError(path_, line(field), field, reason);
}

void JsonInput::check_keys(const json& value, const std::string& field,
                           std::initializer_list<const char*> allowed) const {
  if (!value.is_object()) fail_at(field, "expected an object");
  for (const auto& [key, unused] : value.items()) {
    bool known = false;
    for (const char* a : allowed) known = known || key == a;
    const std::string name = field.empty() ? key : field + "." + key;
    if (!known) fail_at(name, "unknown key " + quote(key));
  }
}

double JsonInput::number(const json& value, const std::string& field, int line) const {
  if (!value.is_number()) fail(field, "expected a number", line);
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(field, "must be finite", line);
  return v;
}

int JsonInput::integer(const json& value, const std::string& field, int line) const {
  if (!value.is_number_integer()) fail(field, "expected an integer", line);
  if (value.is_number_unsigned()
          ? value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<int>::max())
          : value.get<std::int64_t>() < std::numeric_limits<int>::min() ||
                value.get<std::int64_t>() > std::numeric_limits<int>::max()) {
    fail(field, "integer out of range", line);
  }
  return value.get<int>();
}

Eigen::Vector2d JsonInput::vec2(const json& value, const std::string& field, int line) const {
  if (!value.is_array() || value.size() != 2) fail(field, "expected [x, z]", line);
  return {number(value[0], field, line), number(value[1], field, line)};
}

std::vector<Eigen::Vector2d> JsonInput::points(const json& value, const std::string& field,
                                               int line) const {
  if (!value.is_array()) fail(field, "expected a list of [x, z]", line);
  std::vector<Eigen::Vector2d> out;
  for (const json& p : value) out.push_back(vec2(p, field, line));
  return out;
}

std::vector<int> JsonInput::integers(const json& value, const std::string& field, int line) const {
  if (!value.is_array()) fail(field, "expected a list of integers", line);
  std::vector<int> out;
  for (const json& i : value) out.push_back(integer(i, field, line));
  return out;
}

std::string JsonInput::string(const json& value, const std::string& field, int line) const {
  if (!value.is_string()) fail(field, "expected a string", line);
  return value.get<std::string>();
}

double JsonInput::number(const json& value, const std::string& field, const Range& range) const {
  if (!value.is_number()) fail_at(field, "expected a number " + range_text(range));
  const double v = value.get<double>();
  if (!within(v, range)) {
    fail_at(field, "must be " + range_text(range) + " (got " + quote(value.dump()) + ")");
  }
  return v;
}

std::int64_t JsonInput::integer(const json& value, const std::string& field, std::int64_t lo,
                                std::int64_t hi) const {
  const std::string want = "expected a whole number in [" + std::to_string(lo) + ", " +
                           std::to_string(hi) + "] (got " + quote(value.dump()) + ")";
  if (!value.is_number_integer()) fail_at(field, want);
  if (value.is_number_unsigned() &&
      value.get<std::uint64_t>() >
          static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
    fail_at(field, want);
  const std::int64_t v = value.get<std::int64_t>();
  if (v < lo || v > hi) fail_at(field, want);
  return v;
}

std::uint64_t JsonInput::unsigned_integer(const json& value, const std::string& field) const {
  if (value.is_number_unsigned()) return value.get<std::uint64_t>();
  fail_at(field,
          "expected a whole number in [0, 18446744073709551615] (got " + quote(value.dump()) + ")");
}

Eigen::Vector2d JsonInput::vec2(const json& value, const std::string& field,
                                const Range& range) const {
  if (!value.is_array() || value.size() != 2) fail_at(field, "expected [x, z]");
  return {number(value[0], field + "[0]", range), number(value[1], field + "[1]", range)};
}

std::string JsonInput::string(const json& value, const std::string& field) const {
  if (!value.is_string()) fail_at(field, "expected a string");
  return value.get<std::string>();
}

bool JsonInput::boolean(const json& value, const std::string& field) const {
  if (!value.is_boolean()) fail_at(field, "expected true or false");
  return value.get<bool>();
}

}  // namespace hb::game
