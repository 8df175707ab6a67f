#include "src/io/identification_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/io/json_reader.h"

namespace adrc {

namespace {

std::string_view Trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// Splits `line` at commas into `fields` (views into `line`).
void SplitFields(std::string_view line, std::vector<std::string_view>* fields) {
  fields->clear();
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields->push_back(Trim(line.substr(start)));
      return;
    }
    fields->push_back(Trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

// Parses a whole field as a double; false if it is not a number (NaN and inf parse).
bool ParseDouble(std::string_view s, double* out) {
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  if (s.empty()) return false;
  const auto res = std::from_chars(s.data(), s.data() + s.size(), *out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size();
}

std::string Shorten(std::string_view s) {
  if (s.size() <= 40) return std::string(s);
  return std::string(s.substr(0, 37)) + "...";
}

}  // namespace

const std::vector<std::string>& RequiredLogColumns() {
  static const std::vector<std::string> names = {"t",        "q_xc",  "q_yc",  "q_phi", "q_theta1",
                                                 "q_theta2", "v_wl",  "v_wr",  "v_j1",  "v_j2",
                                                 "tau_l",    "tau_r", "tau_1", "tau_2"};
  return names;
}

IdentificationLog LoadIdentificationLog(const std::string& path, const LogReadOptions& options) {
  const std::string text = ReadTextFile(path, "log");
  return ParseIdentificationLog(text, path, options);
}

IdentificationLog ParseIdentificationLog(std::string_view text, const std::string& source,
                                         const LogReadOptions& options) {
  IdentificationLog log;
  log.source = source;
  const std::string where = source.empty() ? std::string("log") : source;
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    text.remove_prefix(3);  // UTF-8 byte-order mark
  }

  // Lines (1-based numbers), blank lines skipped.
  std::size_t pos = 0, line_no = 0;
  auto next_line = [&](std::string_view* line) -> bool {
    while (pos < text.size()) {
      const std::size_t nl = text.find('\n', pos);
      const std::size_t end = nl == std::string_view::npos ? text.size() : nl;
      *line = text.substr(pos, end - pos);
      pos = nl == std::string_view::npos ? text.size() : nl + 1;
      ++line_no;
      if (!Trim(*line).empty()) return true;
    }
    return false;
  };

  std::string_view line;
  if (!next_line(&line)) throw InputError(where + ": empty log (no header row)");
  std::vector<std::string_view> fields;
  SplitFields(line, &fields);
  const std::size_t num_fields = fields.size();
  std::map<std::string, std::size_t, std::less<>> column;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string name(fields[i]);
    if (name.empty()) {
      throw InputError(where + ":" + std::to_string(line_no) + ": header field " +
                       std::to_string(i + 1) + " is empty (the first row must name every column)");
    }
    if (!column.emplace(name, i).second) {
      throw InputError(where + ":" + std::to_string(line_no) + ": column \"" + name +
                       "\" appears twice in the header");
    }
  }
  const std::vector<std::string>& required = RequiredLogColumns();
  std::vector<std::string> missing;
  std::vector<std::size_t> index;
  for (const std::string& name : required) {
    const auto it = column.find(name);
    if (it == column.end()) {
      missing.push_back(name);
    } else {
      index.push_back(it->second);
    }
  }
  if (!missing.empty()) {
    std::ostringstream os;
    os << where << ": missing required column" << (missing.size() > 1 ? "s" : "") << " ";
    for (std::size_t i = 0; i < missing.size(); ++i) {
      os << (i ? ", " : "") << missing[i];
      std::vector<std::string> present;  // columns that are not required: possible typos
      for (const auto& [name, unused] : column) {
        if (std::find(required.begin(), required.end(), name) == required.end())
          present.push_back(name);
      }
      const std::string near = ClosestMatch(missing[i], present);
      if (!near.empty()) os << " (is \"" << near << "\" meant?)";
    }
    os << "; a log needs";
    for (const std::string& name : required) os << " " << name;
    os << " (and optionally F_x, F_y)";
    throw InputError(os.str());
  }
  const bool has_fx = column.count("F_x") > 0, has_fy = column.count("F_y") > 0;
  if (has_fx != has_fy) {
    throw InputError(where + ": column " + (has_fx ? "F_x" : "F_y") + " without " +
                     (has_fx ? "F_y" : "F_x") + ": give both force columns or neither");
  }
  log.has_force = has_fx;
  if (log.has_force) {
    index.push_back(column.find("F_x")->second);
    index.push_back(column.find("F_y")->second);
  }
  for (const auto& [name, i] : column) {
    if (std::find(index.begin(), index.end(), i) == index.end())
      log.ignored_columns.push_back(name);
  }

  // Rows.
  const std::size_t n_values = index.size();
  std::vector<double> values(n_values);
  bool break_pending = false;  // a skipped row since the last kept sample
  auto column_name = [&](std::size_t k) -> std::string {
    return k < required.size() ? required[k] : (k == required.size() ? "F_x" : "F_y");
  };
  while (next_line(&line)) {
    ++log.data_rows;
    SplitFields(line, &fields);
    std::string problem;
    if (fields.size() != num_fields) {
      problem =
          std::to_string(fields.size()) + " fields, the header has " + std::to_string(num_fields);
    } else {
      for (std::size_t k = 0; k < n_values; ++k) {
        const std::string_view f = fields[index[k]];
        if (!ParseDouble(f, &values[k])) {
          problem = column_name(k) + " = \"" + Shorten(f) + "\": not a number";
          break;
        }
        if (!std::isfinite(values[k])) {
          problem = column_name(k) + " = " + Shorten(f) + ": not a finite number";
          break;
        }
      }
    }
    if (!problem.empty()) {
      if (!options.skip_bad_rows) {
        throw InputError(where + ":" + std::to_string(line_no) + ": " + problem +
                         " (--skip-bad-rows drops such rows)");
      }
      log.skipped.push_back("line " + std::to_string(line_no) + ": " + problem);
      break_pending = true;
      continue;
    }
    LogSample s;
    s.t = values[0];
    for (int i = 0; i < 5; ++i) s.q[i] = values[static_cast<std::size_t>(1 + i)];
    for (int i = 0; i < 4; ++i) s.v[i] = values[static_cast<std::size_t>(6 + i)];
    for (int i = 0; i < 4; ++i) s.tau[i] = values[static_cast<std::size_t>(10 + i)];
    if (log.has_force) s.force << values[14], values[15];
    if (!log.samples.empty() && !(s.t > log.samples.back().t)) {
      throw InputError(
          where + ":" + std::to_string(line_no) + ": t = " + FormatNumber(s.t) +
          ": must be greater than the previous t = " + FormatNumber(log.samples.back().t) +
          " (line " + std::to_string(log.lines.back()) + "): time must be strictly increasing");
    }
    if (log.samples.empty() || break_pending) log.segment_starts.push_back(log.samples.size());
    break_pending = false;
    log.samples.push_back(s);
    log.lines.push_back(line_no);
  }
  if (log.samples.size() < std::max<std::size_t>(options.min_samples, 2)) {
    throw InputError(where + ": too few samples: " + std::to_string(log.samples.size()) +
                     " usable data row" + (log.samples.size() == 1 ? "" : "s") + " (at least " +
                     std::to_string(std::max<std::size_t>(options.min_samples, 2)) +
                     " are needed)");
  }

  // Steps within segments, their median, and gaps.
  std::vector<double> steps;
  std::vector<char> is_start(log.samples.size(), 0);
  for (std::size_t s : log.segment_starts) is_start[s] = 1;
  for (std::size_t k = 1; k < log.samples.size(); ++k) {
    if (!is_start[k]) steps.push_back(log.samples[k].t - log.samples[k - 1].t);
  }
  if (steps.empty()) throw InputError(where + ": too few samples: no two consecutive rows");
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2),
                   sorted.end());
  log.median_step = sorted[sorted.size() / 2];
  const double gap = options.max_gap_factor * log.median_step;
  std::vector<std::size_t> starts;
  log.min_step = std::numeric_limits<double>::infinity();
  log.max_step = 0.0;
  for (std::size_t k = 0; k < log.samples.size(); ++k) {
    if (is_start[k]) {
      starts.push_back(k);
      continue;
    }
    const double dt = log.samples[k].t - log.samples[k - 1].t;
    if (dt > gap) {
      std::ostringstream os;
      os << "t = " << FormatNumber(log.samples[k].t) << ": gap of " << FormatNumber(dt)
         << " s after t = " << FormatNumber(log.samples[k - 1].t) << " (line " << log.lines[k - 1]
         << "), more than " << FormatNumber(options.max_gap_factor) << " x the median step "
         << FormatNumber(log.median_step) << " s";
      if (!options.skip_bad_rows) {
        throw InputError(where + ":" + std::to_string(log.lines[k]) + ": " + os.str() +
                         " (--skip-bad-rows splits the log at gaps)");
      }
      log.skipped.push_back("line " + std::to_string(log.lines[k]) + ": " + os.str() +
                            " (log split here)");
      starts.push_back(k);
      continue;
    }
    log.min_step = std::min(log.min_step, dt);
    log.max_step = std::max(log.max_step, dt);
  }
  log.segment_starts = starts;
  if (!std::isfinite(log.min_step)) log.min_step = log.max_step = log.median_step;
  return log;
}

std::string FormatIdentificationLog(const std::vector<LogSample>& samples, bool with_force) {
  std::string out;
  out.reserve(samples.size() * (with_force ? 300 : 260) + 200);
  const std::vector<std::string>& names = RequiredLogColumns();
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out.push_back(',');
    out += names[i];
  }
  if (with_force) out += ",F_x,F_y";
  out.push_back('\n');
  auto number = [&](double x, bool first) {
    if (!first) out.push_back(',');
    AppendNumber(&out, x);
  };
  for (const LogSample& s : samples) {
    number(s.t, true);
    for (int i = 0; i < 5; ++i) number(s.q[i], false);
    for (int i = 0; i < 4; ++i) number(s.v[i], false);
    for (int i = 0; i < 4; ++i) number(s.tau[i], false);
    if (with_force) {
      number(s.force[0], false);
      number(s.force[1], false);
    }
    out.push_back('\n');
  }
  return out;
}

}  // namespace adrc
