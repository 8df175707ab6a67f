#include "src/io/inputs/identification_log.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>

#include "src/common/input_error.h"
#include "src/common/number_format.h"
#include "src/io/json/json_reader.h"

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
  const std::string text = ReadTextFile(path, "log", kMaxCsvFileBytes);
  return ParseIdentificationLog(text, path, options);
}

namespace {

// The non-blank lines of a text with their 1-based line numbers.
class LineReader {
 public:
  explicit LineReader(std::string_view text) : text_(text) {}
  bool Next(std::string_view* line) {
    while (pos_ < text_.size()) {
      const std::size_t nl = text_.find('\n', pos_);
      const std::size_t end = nl == std::string_view::npos ? text_.size() : nl;
      *line = text_.substr(pos_, end - pos_);
      pos_ = nl == std::string_view::npos ? text_.size() : nl + 1;
      ++line_no_;
      if (!Trim(*line).empty()) return true;
    }
    return false;
  }
  std::size_t line_no() const { return line_no_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_no_ = 0;
};

// Where the header puts each value a sample needs.
struct LogColumns {
  std::size_t num_fields = 0;      ///< fields per row
  std::vector<std::size_t> index;  ///< field of each required column (then F_x, F_y)
  bool has_force = false;
  std::vector<std::string> ignored;
};

// "missing required column(s) …; a log needs …", with a did-you-mean among the other columns.
std::string MissingColumnsMessage(const std::string& where, const std::vector<std::string>& missing,
                                  const std::map<std::string, std::size_t, std::less<>>& column) {
  const std::vector<std::string>& required = RequiredLogColumns();
  std::vector<std::string> present;  // columns that are not required: possible typos
  for (const auto& [name, unused] : column) {
    if (std::find(required.begin(), required.end(), name) == required.end())
      present.push_back(name);
  }
  std::ostringstream os;
  os << where << ": missing required column" << (missing.size() > 1 ? "s" : "") << " ";
  for (std::size_t i = 0; i < missing.size(); ++i) {
    os << (i ? ", " : "") << missing[i];
    const std::string near = ClosestMatch(missing[i], present);
    if (!near.empty()) os << " (is \"" << near << "\" meant?)";
  }
  os << "; a log needs";
  for (const std::string& name : required) os << " " << name;
  os << " (and optionally F_x, F_y)";
  return os.str();
}

// The header row's columns by name: every field named once, the required ones present, the
// force columns both or neither.
std::map<std::string, std::size_t, std::less<>> HeaderColumns(
    const std::vector<std::string_view>& fields, const std::string& at) {
  std::map<std::string, std::size_t, std::less<>> column;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    const std::string name(fields[i]);
    if (name.empty()) {
      throw InputError(at + ": header field " + std::to_string(i + 1) +
                       " is empty (the first row must name every column)");
    }
    if (!column.emplace(name, i).second) {
      throw InputError(at + ": column \"" + name + "\" appears twice in the header");
    }
  }
  return column;
}

LogColumns ReadHeader(const std::vector<std::string_view>& fields, const std::string& where,
                      std::size_t line_no) {
  const auto column = HeaderColumns(fields, where + ":" + std::to_string(line_no));
  LogColumns out;
  out.num_fields = fields.size();
  std::vector<std::string> missing;
  for (const std::string& name : RequiredLogColumns()) {
    const auto it = column.find(name);
    if (it == column.end()) {
      missing.push_back(name);
    } else {
      out.index.push_back(it->second);
    }
  }
  if (!missing.empty()) throw InputError(MissingColumnsMessage(where, missing, column));
  const bool has_fx = column.count("F_x") > 0, has_fy = column.count("F_y") > 0;
  if (has_fx != has_fy) {
    throw InputError(where + ": column " + (has_fx ? "F_x" : "F_y") + " without " +
                     (has_fx ? "F_y" : "F_x") + ": give both force columns or neither");
  }
  out.has_force = has_fx;
  if (out.has_force) {
    out.index.push_back(column.find("F_x")->second);
    out.index.push_back(column.find("F_y")->second);
  }
  for (const auto& [name, i] : column) {
    if (std::find(out.index.begin(), out.index.end(), i) == out.index.end())
      out.ignored.push_back(name);
  }
  return out;
}

// The values of one data row into *values, or what is wrong with the row ("" if nothing).
std::string ParseRow(const std::vector<std::string_view>& fields, const LogColumns& columns,
                     std::vector<double>* values) {
  if (fields.size() != columns.num_fields) {
    return std::to_string(fields.size()) + " fields, the header has " +
           std::to_string(columns.num_fields);
  }
  const std::vector<std::string>& required = RequiredLogColumns();
  // The column's name, built only for a message (this loop runs for every field of the log).
  const auto name = [&](std::size_t k) -> std::string {
    return k < required.size() ? required[k] : (k == required.size() ? "F_x" : "F_y");
  };
  for (std::size_t k = 0; k < columns.index.size(); ++k) {
    const std::string_view f = fields[columns.index[k]];
    if (!ParseDouble(f, &(*values)[k])) return name(k) + " = \"" + Shorten(f) + "\": not a number";
    if (!std::isfinite((*values)[k])) return name(k) + " = " + Shorten(f) + ": not a finite number";
  }
  return "";
}

LogSample SampleOf(const std::vector<double>& values, bool has_force) {
  LogSample s;
  s.t = values[0];
  for (int i = 0; i < 5; ++i) s.q[i] = values[static_cast<std::size_t>(1 + i)];
  for (int i = 0; i < 4; ++i) s.v[i] = values[static_cast<std::size_t>(6 + i)];
  for (int i = 0; i < 4; ++i) s.tau[i] = values[static_cast<std::size_t>(10 + i)];
  if (has_force) s.force << values[14], values[15];
  return s;
}

// Reads every data row into log->samples (bad rows refused, or skipped and splitting the log
// into segments), time strictly increasing.
void ReadRows(LineReader* lines, const LogColumns& columns, const std::string& where,
              const LogReadOptions& options, IdentificationLog* log) {
  std::vector<std::string_view> fields;
  std::vector<double> values(columns.index.size());
  bool break_pending = false;  // a skipped row since the last kept sample
  std::string_view line;
  while (lines->Next(&line)) {
    ++log->data_rows;
    SplitFields(line, &fields);
    const auto at = [&] { return where + ":" + std::to_string(lines->line_no()); };
    if (const std::string problem = ParseRow(fields, columns, &values); !problem.empty()) {
      if (!options.skip_bad_rows) {
        throw InputError(at() + ": " + problem + " (--skip-bad-rows drops such rows)");
      }
      log->skipped.push_back("line " + std::to_string(lines->line_no()) + ": " + problem);
      break_pending = true;
      continue;
    }
    const LogSample s = SampleOf(values, log->has_force);
    if (!log->samples.empty() && !(s.t > log->samples.back().t)) {
      throw InputError(
          at() + ": t = " + FormatNumber(s.t) +
          ": must be greater than the previous t = " + FormatNumber(log->samples.back().t) +
          " (line " + std::to_string(log->lines.back()) + "): time must be strictly increasing");
    }
    if (log->samples.empty() || break_pending) log->segment_starts.push_back(log->samples.size());
    break_pending = false;
    log->samples.push_back(s);
    log->lines.push_back(lines->line_no());
  }
}

// The median of the steps within segments.
double MedianStep(const IdentificationLog& log, const std::vector<char>& is_start,
                  const std::string& where) {
  std::vector<double> steps;
  for (std::size_t k = 1; k < log.samples.size(); ++k) {
    if (!is_start[k]) steps.push_back(log.samples[k].t - log.samples[k - 1].t);
  }
  if (steps.empty()) throw InputError(where + ": too few samples: no two consecutive rows");
  std::nth_element(steps.begin(), steps.begin() + static_cast<long>(steps.size() / 2), steps.end());
  return steps[steps.size() / 2];
}

// Steps within segments, their median and range, and gaps (refused, or splitting the log).
void SplitAtGaps(const std::string& where, const LogReadOptions& options, IdentificationLog* log) {
  std::vector<char> is_start(log->samples.size(), 0);
  for (std::size_t s : log->segment_starts) is_start[s] = 1;
  log->median_step = MedianStep(*log, is_start, where);
  const double gap = options.max_gap_factor * log->median_step;
  std::vector<std::size_t> starts;
  log->min_step = std::numeric_limits<double>::infinity();
  log->max_step = 0.0;
  for (std::size_t k = 0; k < log->samples.size(); ++k) {
    if (is_start[k]) {
      starts.push_back(k);
      continue;
    }
    const double dt = log->samples[k].t - log->samples[k - 1].t;
    if (dt > gap) {
      std::ostringstream os;
      os << "t = " << FormatNumber(log->samples[k].t) << ": gap of " << FormatNumber(dt)
         << " s after t = " << FormatNumber(log->samples[k - 1].t) << " (line " << log->lines[k - 1]
         << "), more than " << FormatNumber(options.max_gap_factor) << " x the median step "
         << FormatNumber(log->median_step) << " s";
      if (!options.skip_bad_rows) {
        throw InputError(where + ":" + std::to_string(log->lines[k]) + ": " + os.str() +
                         " (--skip-bad-rows splits the log at gaps)");
      }
      log->skipped.push_back("line " + std::to_string(log->lines[k]) + ": " + os.str() +
                             " (log split here)");
      starts.push_back(k);
      continue;
    }
    log->min_step = std::min(log->min_step, dt);
    log->max_step = std::max(log->max_step, dt);
  }
  log->segment_starts = starts;
  if (!std::isfinite(log->min_step)) log->min_step = log->max_step = log->median_step;
}

}  // namespace

IdentificationLog ParseIdentificationLog(std::string_view text, const std::string& source,
                                         const LogReadOptions& options) {
  IdentificationLog log;
  log.source = source;
  const std::string where = source.empty() ? std::string("log") : source;
  if (text.size() >= 3 && static_cast<unsigned char>(text[0]) == 0xEF &&
      static_cast<unsigned char>(text[1]) == 0xBB && static_cast<unsigned char>(text[2]) == 0xBF) {
    text.remove_prefix(3);  // UTF-8 byte-order mark
  }
  LineReader lines(text);
  std::string_view header;
  if (!lines.Next(&header)) throw InputError(where + ": empty log (no header row)");
  std::vector<std::string_view> fields;
  SplitFields(header, &fields);
  const LogColumns columns = ReadHeader(fields, where, lines.line_no());
  log.has_force = columns.has_force;
  log.ignored_columns = columns.ignored;
  ReadRows(&lines, columns, where, options, &log);
  const std::size_t min_samples = std::max<std::size_t>(options.min_samples, 2);
  if (log.samples.size() < min_samples) {
    throw InputError(where + ": too few samples: " + std::to_string(log.samples.size()) +
                     " usable data row" + (log.samples.size() == 1 ? "" : "s") + " (at least " +
                     std::to_string(min_samples) + " are needed)");
  }
  SplitAtGaps(where, options, &log);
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
