#include "src/io/inputs/trajectory_csv.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/io/json/json_reader.h"

namespace adrc {

namespace {

// CSV helpers.
std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) {
    s.remove_suffix(1);
  }
  return s;
}

std::vector<std::string_view> SplitCommas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(
        Trim(line.substr(start, comma == std::string_view::npos ? line.npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

}  // namespace

// -----------------------------------------------------------------------------------------------

void LoadTrajectoryCsv(const std::string& path, SampledTrajectory* out) {
  static constexpr std::array<std::string_view, 5> kColumns = {"t", "x_a", "y_a", "x_c", "y_c"};
  std::string text = ReadTextFile(path, "trajectory CSV", kMaxCsvFileBytes);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);  // UTF-8 byte-order mark
  auto fail = [&](std::size_t line, const std::string& what) {
    throw InputError(path + ":" + std::to_string(line) + ": " + what);
  };
  out->time.clear();
  out->position.clear();
  out->second_derivative.clear();
  bool have_header = false;
  std::size_t line_number = 0, start = 0;
  while (start <= text.size()) {
    const std::size_t newline = text.find('\n', start);
    const std::string_view raw = std::string_view(text).substr(
        start, newline == std::string::npos ? std::string::npos : newline - start);
    start = newline == std::string::npos ? text.size() + 1 : newline + 1;
    ++line_number;
    const std::string_view line = Trim(raw);
    if (line.empty()) continue;
    const std::vector<std::string_view> fields = SplitCommas(line);
    if (!have_header) {
      bool ok = fields.size() == kColumns.size();
      for (std::size_t i = 0; ok && i < kColumns.size(); ++i) ok = fields[i] == kColumns[i];
      if (!ok) {
        fail(line_number,
             "header must be \"t,x_a,y_a,x_c,y_c\", got \"" + std::string(line) + "\"");
      }
      have_header = true;
      continue;
    }
    if (fields.size() != kColumns.size()) {
      fail(line_number, "expected 5 comma-separated values (t,x_a,y_a,x_c,y_c), got " +
                            std::to_string(fields.size()));
    }
    std::array<double, 5> v{};
    for (std::size_t i = 0; i < kColumns.size(); ++i) {
      const std::string_view f = fields[i];
      const auto [end, ec] = std::from_chars(f.data(), f.data() + f.size(), v[i]);
      if (f.empty() || ec != std::errc() || end != f.data() + f.size() || !std::isfinite(v[i])) {
        fail(line_number, "column " + std::string(kColumns[i]) + " = \"" + std::string(f) +
                              "\": must be a finite number");
      }
    }
    if (!out->time.empty() && !(v[0] > out->time.back())) {
      fail(line_number, "t = " + FormatNumber(v[0]) + ": must be greater than the previous t = " +
                            FormatNumber(out->time.back()) + " (time must be strictly increasing)");
    }
    out->time.push_back(v[0]);
    out->position.emplace_back(v[1], v[2], v[3], v[4]);
  }
  if (!have_header) fail(1, "empty file: expected the header \"t,x_a,y_a,x_c,y_c\"");
  if (out->time.size() < 2) {
    throw InputError(path + ": a sampled trajectory needs at least 2 data rows, got " +
                     std::to_string(out->time.size()));
  }
  if (const std::string err = out->Prepare(); !err.empty()) throw InputError(path + ": " + err);
}

}  // namespace adrc
