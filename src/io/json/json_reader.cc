#include "src/io/json/json_reader.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstring>

#include "src/common/message_prefix.h"

namespace adrc {

namespace {

const nlohmann::json& EmptyJsonObject() {
  static const nlohmann::json empty = nlohmann::json::object();
  return empty;
}

std::string TypeArticle(const nlohmann::json& v) {
  switch (v.type()) {
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::null:
      return "null";
    default:
      return "a number";
  }
}

bool IsIdentifier(std::string_view key) {
  if (key.empty()) return false;
  if (!(std::isalpha(static_cast<unsigned char>(key[0])) || key[0] == '_')) return false;
  return std::all_of(key.begin(), key.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
  });
}

std::string FileKind(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  return "of another kind";
}

// Removes nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: " prefix.
std::string ParseErrorDetail(const std::string& what) {
  std::string s = what;
  if (const auto p = s.find("] "); s.rfind("[json.exception.", 0) == 0 && p != std::string::npos) {
    s = s.substr(p + 2);
  }
  if (s.rfind("parse error", 0) == 0) {
    if (const auto p = s.find(": "); p != std::string::npos) s = s.substr(p + 2);
  }
  return s;
}

// Compact JSON of `v` appended to *out, stopping once *out holds `limit` characters: each level
// of nesting writes at least one character, so the recursion is at most `limit` deep.
void AppendBoundedDump(const nlohmann::json& v, std::size_t limit, std::string* out) {
  if (out->size() >= limit) return;
  const auto dump = [](const nlohmann::json& x) {
    return x.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  };
  if (v.is_string()) {
    const std::string& str = v.get_ref<const std::string&>();
    *out += dump(nlohmann::json(str.substr(0, limit)));
  } else if (v.is_array()) {
    *out += '[';
    bool first = true;
    for (const auto& e : v) {
      if (out->size() >= limit) return;
      if (!first) *out += ',';
      first = false;
      AppendBoundedDump(e, limit, out);
    }
    *out += ']';
  } else if (v.is_object()) {
    *out += '{';
    bool first = true;
    for (const auto& [key, e] : v.items()) {
      if (out->size() >= limit) return;
      if (!first) *out += ',';
      first = false;
      *out += dump(nlohmann::json(key.substr(0, limit))) + ':';
      AppendBoundedDump(e, limit, out);
    }
    *out += '}';
  } else {
    *out += dump(v);
  }
}

// Refuses nesting deeper than kMaxJsonDepth before parsing (the parser's value tree and
// everything that walks it recursively never see it). Syntax errors are left to the parser.
void CheckNestingDepth(std::string_view text, const std::string& source) {
  int depth = 0;
  bool in_string = false, escaped = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        in_string = false;
      }
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > kMaxJsonDepth) {
        const auto [line, column] = LineColumnOfByte(text, i + 1);
        throw InputError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                         ": JSON nesting deeper than " + std::to_string(kMaxJsonDepth) +
                         " levels at byte " + std::to_string(i + 1) +
                         " (the limit for every JSON input)");
      }
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}

}  // namespace

// ---- NumberRange ----

bool NumberRange::Contains(double x) const {
  if (!std::isfinite(x)) return false;
  if (lo_inclusive ? x < lo : x <= lo) return false;
  if (hi_inclusive ? x > hi : x >= hi) return false;
  return true;
}

std::string NumberRange::Describe() const {
  const bool has_lo = std::isfinite(lo), has_hi = std::isfinite(hi);
  if (!has_lo && !has_hi) return "must be a finite number";
  if (has_lo && !has_hi)
    return std::string("must be ") + (lo_inclusive ? ">= " : "> ") + FormatNumber(lo);
  if (!has_lo && has_hi)
    return std::string("must be ") + (hi_inclusive ? "<= " : "< ") + FormatNumber(hi);
  return std::string("must be in ") + (lo_inclusive ? "[" : "(") + FormatNumber(lo) + ", " +
         FormatNumber(hi) + (hi_inclusive ? "]" : ")");
}

// ---- free functions ----

std::string FormatJsonForMessage(const nlohmann::json& value) {
  if (value.is_number_float() && !std::isfinite(value.get<double>())) {
    return FormatNumber(value.get<double>());
  }
  constexpr std::size_t kMax = 60;
  std::string s;
  AppendBoundedDump(value, kMax + 1, &s);
  if (s.size() > kMax) {
    std::size_t cut = kMax - 3;
    while (cut > 0 && (static_cast<unsigned char>(s[cut]) & 0xC0) == 0x80) --cut;  // UTF-8
    s = s.substr(0, cut) + "...";
  }
  return s;
}

std::string JsonKeyPath(const std::string& parent, std::string_view key) {
  if (IsIdentifier(key)) return parent + "." + std::string(key);
  return parent + "[" + nlohmann::json(std::string(key)).dump() + "]";
}

std::pair<std::size_t, std::size_t> LineColumnOfByte(std::string_view text, std::size_t byte) {
  // `byte` counts the characters read, the offending one included: index byte − 1.
  const std::size_t end = std::min(byte == 0 ? 0 : byte - 1, text.size());
  std::size_t line = 1, column = 1;
  for (std::size_t i = 0; i < end; ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
  return {line, column};
}

nlohmann::json ParseJsonStrict(std::string_view text, const std::string& source) {
  // Duplicate keys are found with the parser callback, which sees every key as it is read.
  struct Frame {
    bool is_object = false;
    std::string key;        // the current key (objects)
    std::size_t index = 0;  // the current element (arrays)
    std::set<std::string> keys;
  };
  std::vector<Frame> stack;
  auto path_of_top = [&stack]() {
    std::string path = "$";
    for (std::size_t i = 0; i + 1 < stack.size(); ++i) {
      path = stack[i].is_object ? JsonKeyPath(path, stack[i].key)
                                : path + "[" + std::to_string(stack[i].index) + "]";
    }
    return path;
  };
  auto element_done = [&stack]() {
    if (!stack.empty() && !stack.back().is_object) ++stack.back().index;
  };
  const nlohmann::json::parser_callback_t callback =
      [&](int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        using Event = nlohmann::json::parse_event_t;
        switch (event) {
          case Event::object_start:
            stack.push_back(Frame{true, {}, 0, {}});
            break;
          case Event::array_start:
            stack.push_back(Frame{false, {}, 0, {}});
            break;
          case Event::key: {
            Frame& top = stack.back();
            top.key = parsed.get<std::string>();
            if (!top.keys.insert(top.key).second) {
              throw InputError(MessagePrefix(source) + JsonKeyPath(path_of_top(), top.key) +
                               ": duplicate key (a key may appear only once in an object)");
            }
            break;
          }
          case Event::object_end:
          case Event::array_end:
            stack.pop_back();
            element_done();
            break;
          case Event::value:
            element_done();
            break;
        }
        return true;
      };
  CheckNestingDepth(text, source);
  try {
    return nlohmann::json::parse(text.begin(), text.end(), callback, /*allow_exceptions=*/true,
                                 /*ignore_comments=*/false);
  } catch (const nlohmann::json::parse_error& e) {
    const auto [line, column] = LineColumnOfByte(text, e.byte);
    throw InputError(source + ":" + std::to_string(line) + ":" + std::to_string(column) +
                     ": JSON syntax error: " + ParseErrorDetail(e.what()));
  } catch (const nlohmann::json::out_of_range& e) {
    // A number beyond the range of a double (e.g. 1e999): the path of the value being read.
    std::string path = "$";
    if (!stack.empty()) {
      const Frame& top = stack.back();
      path = top.is_object ? JsonKeyPath(path_of_top(), top.key)
                           : path_of_top() + "[" + std::to_string(top.index) + "]";
    }
    // nlohmann's message: "... number overflow parsing '1e999'".
    const std::string what = e.what();
    std::string literal = "the number";
    if (const auto open = what.find("parsing '"); open != std::string::npos) {
      const auto begin = open + 9;
      const auto close = what.find('\'', begin);
      if (close != std::string::npos) literal = what.substr(begin, close - begin);
    }
    throw InputError(MessagePrefix(source) + path + " = " + literal +
                     ": must be a finite number (the literal is beyond the range of a double)");
  }
}

std::string ReadTextFile(const std::filesystem::path& path, std::string_view what,
                         std::uint64_t max_bytes) {
  const std::string prefix = path.string() + ": cannot read " + std::string(what) + ": ";
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused below).
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);
  if (fd < 0) throw InputError(prefix + std::strerror(errno));
  auto fail = [&](const std::string& why) {
    ::close(fd);
    throw InputError(prefix + why);
  };
  struct stat st {};
  if (::fstat(fd, &st) != 0) fail(std::strerror(errno));
  if (!S_ISREG(st.st_mode)) fail("not a regular file (" + FileKind(st.st_mode) + ")");
  if (static_cast<std::uint64_t>(st.st_size) > max_bytes) {
    fail(std::to_string(st.st_size) + " bytes, more than the limit of " +
         std::to_string(max_bytes) + " bytes");
  }
  std::string out;
  char buffer[1 << 16];
  while (true) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail(std::strerror(errno));
    }
    if (n == 0) break;
    out.append(buffer, static_cast<std::size_t>(n));
    if (out.size() > max_bytes) {  // a file that grows while it is read
      fail("more than the limit of " + std::to_string(max_bytes) + " bytes");
    }
  }
  ::close(fd);
  return out;
}

// ---- JsonNode ----

void JsonNode::Fail(std::string_view what) const {
  throw InputError(MessagePrefix(*source_) + path_ + " = " + FormatJsonForMessage(*value_) + ": " +
                   std::string(what));
}

double JsonNode::CheckedNumber(const NumberRange& range, std::optional<double> null_value) const {
  if (value_->is_null() && null_value) return *null_value;
  if (!value_->is_number()) {
    Fail("must be a number" + std::string(null_value ? " or null" : "") + ", not " +
         TypeArticle(*value_));
  }
  const double x = value_->get<double>();
  if (!range.Contains(x)) Fail(range.Describe());
  return x;
}

double JsonNode::Number(const NumberRange& range) const {
  return CheckedNumber(range, std::nullopt);
}

double JsonNode::NullableNumber(const NumberRange& range, double null_value) const {
  return CheckedNumber(range, null_value);
}

bool JsonNode::Bool() const {
  if (!value_->is_boolean()) Fail("must be true or false, not " + TypeArticle(*value_));
  return value_->get<bool>();
}

std::string JsonNode::String() const {
  if (!value_->is_string()) Fail("must be a string, not " + TypeArticle(*value_));
  return value_->get<std::string>();
}

std::uint64_t JsonNode::Uint64() const {
  if (value_->is_number_unsigned()) return value_->get<std::uint64_t>();
  if (value_->is_number_integer() && value_->get<std::int64_t>() >= 0) {
    return static_cast<std::uint64_t>(value_->get<std::int64_t>());
  }
  Fail("must be an integer in [0, 18446744073709551615]");
}

long long JsonNode::Integer(long long lo, long long hi) const {
  const std::string allowed =
      "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  if (value_->is_number_unsigned()) {
    const std::uint64_t u = value_->get<std::uint64_t>();
    // nlohmann stores every non-negative integer literal as unsigned: check both bounds here.
    if (hi < 0 || u > static_cast<std::uint64_t>(hi) ||
        (lo > 0 && u < static_cast<std::uint64_t>(lo))) {
      Fail(allowed);
    }
    return static_cast<long long>(u);
  }
  if (!value_->is_number_integer()) Fail(allowed);
  const long long v = value_->get<long long>();
  if (v < lo || v > hi) Fail(allowed);
  return v;
}

std::size_t JsonNode::ArraySize(std::size_t min_size, std::size_t max_size) const {
  auto describe = [&]() {
    if (min_size == max_size) return "must be an array of " + std::to_string(min_size);
    if (max_size == std::numeric_limits<std::size_t>::max()) {
      return "must be an array of at least " + std::to_string(min_size);
    }
    return "must be an array of " + std::to_string(min_size) + " to " + std::to_string(max_size);
  };
  if (!value_->is_array()) Fail(describe() + " elements, not " + TypeArticle(*value_));
  const std::size_t n = value_->size();
  if (n < min_size || n > max_size) {
    Fail(describe() + " elements (got " + std::to_string(n) + ")");
  }
  return n;
}

JsonNode JsonNode::Element(std::size_t i) const {
  return JsonNode((*value_)[i], path_ + "[" + std::to_string(i) + "]", *source_);
}

JsonObjectReader JsonNode::Object() const { return JsonObjectReader(*this); }

// ---- JsonObjectReader ----

JsonObjectReader::JsonObjectReader(JsonNode node) : node_(std::move(node)) {
  if (!node_.value().is_object())
    node_.Fail("must be an object, not " + TypeArticle(node_.value()));
}

JsonObjectReader JsonObjectReader::Empty(std::string path, const std::string& source) {
  return JsonObjectReader(JsonNode(EmptyJsonObject(), std::move(path), source));
}

bool JsonObjectReader::Contains(std::string_view key) const {
  return node_.value().contains(std::string(key));
}

std::optional<JsonNode> JsonObjectReader::Get(std::string_view key) {
  Allow(key);
  const auto it = node_.value().find(std::string(key));
  if (it == node_.value().end()) return std::nullopt;
  return JsonNode(*it, KeyPath(key), node_.source());
}

JsonNode JsonObjectReader::Required(std::string_view key, std::string_view hint) {
  std::optional<JsonNode> node = Get(key);
  if (!node) {
    std::string msg = MessagePrefix(node_.source()) + KeyPath(key) + ": missing required key";
    if (!hint.empty()) msg += " (" + std::string(hint) + ")";
    throw InputError(msg);
  }
  return *node;
}

bool JsonObjectReader::Read(std::string_view key, double* out, const NumberRange& range) {
  const std::optional<JsonNode> node = Get(key);
  if (!node) return false;
  *out = node->Number(range);
  return true;
}

bool JsonObjectReader::Read(std::string_view key, bool* out) {
  const std::optional<JsonNode> node = Get(key);
  if (!node) return false;
  *out = node->Bool();
  return true;
}

bool JsonObjectReader::Read(std::string_view key, std::string* out) {
  const std::optional<JsonNode> node = Get(key);
  if (!node) return false;
  *out = node->String();
  return true;
}

bool JsonObjectReader::Read(std::string_view key, std::uint64_t* out) {
  const std::optional<JsonNode> node = Get(key);
  if (!node) return false;
  *out = node->Uint64();
  return true;
}

JsonObjectReader JsonObjectReader::Object(std::string_view key) {
  const std::optional<JsonNode> node = Get(key);
  if (!node) return Empty(KeyPath(key), node_.source());
  return node->Object();
}

void JsonObjectReader::Finish() const {
  for (const auto& [key, value] : node_.value().items()) {
    if (allowed_.count(key) != 0) continue;
    const std::vector<std::string> allowed(allowed_.begin(), allowed_.end());
    std::string what = "unknown key";
    if (const std::string suggestion = ClosestMatch(key, allowed); !suggestion.empty()) {
      what += " (did you mean \"" + suggestion + "\"?)";
    }
    if (allowed.empty()) {
      what += "; this object takes no keys";
    } else {
      what += "; allowed keys here:";
      for (std::size_t i = 0; i < allowed.size(); ++i) what += (i ? ", " : " ") + allowed[i];
    }
    JsonNode(value, KeyPath(key), node_.source()).Fail(what);
  }
}

}  // namespace adrc
