#pragma once
// A small strict reader for JSON configuration files.
//
// Every value is reached through a JsonNode that knows its JSON path ("$.plant.m0",
// "$.controller.adrc.feedback.theta1[1]") and the file it came from, so that every error reads
//   <source>: <path> = <offending value>: <what is allowed>
// and is thrown as adrc::InputError. A JsonObjectReader remembers which keys were asked for;
// Finish() then rejects any other key, with a "did you mean" suggestion when an allowed key is
// within edit distance 2.
//
// Typical use:
//   JsonObjectReader plant = root.Object("plant");   // absent: an empty object (all defaults)
//   plant.Read("m0", &p.m0, NumberRange::Positive());
//   plant.Read("viscous", &p.viscous, NumberRange::NonNegative(), ArrayForm::kScalarOrArray);
//   plant.Finish();

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "src/common/closest_match.h"  // EditDistance, ClosestMatch
#include "src/common/input_error.h"
#include "src/common/number_format.h"  // FormatNumber

namespace adrc {

/// An allowed interval of finite numbers (non-finite numbers are never allowed).
struct NumberRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_inclusive = true;
  bool hi_inclusive = true;

  static NumberRange Finite() { return {}; }
  static NumberRange Positive() { return {0.0, kInf, false, true}; }
  static NumberRange NonNegative() { return {0.0, kInf, true, true}; }
  /// (lo, hi), both ends excluded.
  static NumberRange Open(double lo, double hi) { return {lo, hi, false, false}; }
  /// [lo, hi], both ends included.
  static NumberRange Closed(double lo, double hi) { return {lo, hi, true, true}; }

  bool Contains(double x) const;
  /// "must be > 0", "must be in (0, 1)", "must be a finite number", ….
  std::string Describe() const;

  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

/// How a fixed-size numeric array may be written.
enum class ArrayForm {
  kArrayOnly,      ///< exactly N numbers
  kScalarOrArray,  ///< one number (the same for all N) or exactly N numbers
};

/// The deepest nesting of arrays and objects any JSON input may have (deeper files are refused
/// before parsing, so that no recursive code ever meets them).
inline constexpr int kMaxJsonDepth = 64;
/// The largest JSON input file read (64 MiB); larger files and non-regular files are refused
/// before reading.
inline constexpr std::uint64_t kMaxJsonFileBytes = std::uint64_t{64} << 20;
/// The largest CSV input file read (logs, trajectories: 1 GiB).
inline constexpr std::uint64_t kMaxCsvFileBytes = std::uint64_t{1} << 30;

/// `value` as compact JSON for an error message, shortened to about 60 characters. Only the
/// first characters are ever written, so the cost is bounded whatever the size or depth.
std::string FormatJsonForMessage(const nlohmann::json& value);
/// "$.a.b" for an identifier key, "$.a[\"odd key\"]" otherwise.
std::string JsonKeyPath(const std::string& parent, std::string_view key);

/// 1-based line and column of the byte at 1-based position `byte` of `text` (a parse error's
/// position as nlohmann::json::parse_error::byte gives it).
std::pair<std::size_t, std::size_t> LineColumnOfByte(std::string_view text, std::size_t byte);

/// Parses `text` strictly: a syntax error throws InputError "<source>:<line>:<col>: JSON syntax
/// error: …"; a key given twice in one object throws InputError "<source>: <path>: duplicate
/// key …"; nesting deeper than kMaxJsonDepth throws InputError "<source>:<line>:<col>: JSON
/// nesting deeper than 64 levels at byte N" before parsing. No comments, no trailing commas
/// (plain RFC 8259).
nlohmann::json ParseJsonStrict(std::string_view text, const std::string& source);

/// The whole content of a file; throws InputError "<path>: cannot read <what>: <strerror>".
/// Refuses, before reading, what is not a regular file (a device, a FIFO, a directory; a
/// symlink to a regular file is fine) and a file of more than `max_bytes` bytes.
std::string ReadTextFile(const std::filesystem::path& path, std::string_view what = "file",
                         std::uint64_t max_bytes = kMaxJsonFileBytes);

class JsonObjectReader;

/// A JSON value together with its path and source, for checked conversions. Holds references:
/// `value` and `source` must outlive the node.
class JsonNode {
 public:
  JsonNode(const nlohmann::json& value, std::string path, const std::string& source)
      : value_(&value), path_(std::move(path)), source_(&source) {}

  const nlohmann::json& value() const { return *value_; }
  const std::string& path() const { return path_; }
  const std::string& source() const { return *source_; }

  /// Throws InputError "<source>: <path> = <value>: <what>".
  [[noreturn]] void Fail(std::string_view what) const;

  bool IsNull() const { return value_->is_null(); }
  /// A JSON number in `range`.
  double Number(const NumberRange& range = NumberRange::Finite()) const;
  /// As Number(), but JSON null gives `null_value`.
  double NullableNumber(const NumberRange& range, double null_value) const;
  bool Bool() const;
  std::string String() const;
  /// A JSON integer in [0, 2^64 − 1] (1.0 is not an integer here).
  std::uint64_t Uint64() const;
  /// A JSON integer in [lo, hi].
  long long Integer(long long lo, long long hi) const;
  /// The size of a JSON array; fails unless it is an array with a size in [min_size, max_size].
  std::size_t ArraySize(std::size_t min_size = 0,
                        std::size_t max_size = std::numeric_limits<std::size_t>::max()) const;
  /// Element i of an array (check ArraySize first).
  JsonNode Element(std::size_t i) const;
  /// Exactly N numbers in `range` (or one, broadcast, if `form` allows). A JSON null, as the
  /// whole value or as an element, gives `null_value` if one is given and is an error otherwise.
  template <std::size_t N>
  std::array<double, N> Numbers(const NumberRange& range, ArrayForm form,
                                std::optional<double> null_value = std::nullopt) const;
  /// A strict reader over this value, which must be an object.
  JsonObjectReader Object() const;

 private:
  double CheckedNumber(const NumberRange& range, std::optional<double> null_value) const;

  const nlohmann::json* value_;
  std::string path_;
  const std::string* source_;
};

/// Reads the members of one JSON object and rejects the keys nobody asked for.
class JsonObjectReader {
 public:
  /// Fails (InputError) unless `node` is a JSON object.
  explicit JsonObjectReader(JsonNode node);
  /// A reader over an empty object at `path` (for an absent optional section).
  static JsonObjectReader Empty(std::string path, const std::string& source);

  const JsonNode& node() const { return node_; }
  const std::string& path() const { return node_.path(); }
  std::string KeyPath(std::string_view key) const { return JsonKeyPath(node_.path(), key); }

  /// Marks `key` as allowed (Finish() will accept it) without reading it.
  void Allow(std::string_view key) { allowed_.emplace(key); }
  /// True if the object has `key` (does not mark it as allowed).
  bool Contains(std::string_view key) const;
  /// The member `key` if present; marks `key` as allowed either way.
  std::optional<JsonNode> Get(std::string_view key);
  /// The member `key`; fails with "<source>: <path>.<key>: missing required key (<hint>)".
  JsonNode Required(std::string_view key, std::string_view hint = {});

  // Each Read() leaves *out unchanged (the default) when the key is absent and returns whether
  // it was present.
  bool Read(std::string_view key, double* out, const NumberRange& range = NumberRange::Finite());
  bool Read(std::string_view key, bool* out);
  bool Read(std::string_view key, std::string* out);
  bool Read(std::string_view key, std::uint64_t* out);
  template <std::size_t N>
  bool Read(std::string_view key, std::array<double, N>* out, const NumberRange& range,
            ArrayForm form, std::optional<double> null_value = std::nullopt) {
    const std::optional<JsonNode> node = Get(key);
    if (!node) return false;
    *out = node->Numbers<N>(range, form, null_value);
    return true;
  }

  /// The member object `key`; an empty object at that path when absent.
  JsonObjectReader Object(std::string_view key);

  /// Fails on the first key (in key order) that was never asked for.
  void Finish() const;

 private:
  JsonNode node_;
  std::set<std::string, std::less<>> allowed_;
};

// ---- template implementation ----

template <std::size_t N>
std::array<double, N> JsonNode::Numbers(const NumberRange& range, ArrayForm form,
                                        std::optional<double> null_value) const {
  std::array<double, N> out{};
  const bool scalar_ok = form == ArrayForm::kScalarOrArray;
  if (scalar_ok && (value_->is_number() || (value_->is_null() && null_value))) {
    out.fill(CheckedNumber(range, null_value));
    return out;
  }
  if (!value_->is_array() || value_->size() != N) {
    std::string what = scalar_ok ? "must be a number or an array of " : "must be an array of ";
    what += std::to_string(N) + (N == 1 ? " number" : " numbers");
    if (value_->is_array()) what += " (got " + std::to_string(value_->size()) + ")";
    Fail(what);
  }
  for (std::size_t i = 0; i < N; ++i) out[i] = Element(i).CheckedNumber(range, null_value);
  return out;
}

}  // namespace adrc
