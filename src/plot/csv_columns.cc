#include "src/plot/csv_columns.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <sstream>
#include <stdexcept>
#include <string_view>

namespace adrc {

namespace {

[[noreturn]] void Fail(const std::string& path, const std::string& what) {
  throw std::runtime_error("CSV file '" + path + "': " + what);
}

// Calls `line(number, text)` for every line (1-based numbers, text without '\n'), reading in
// large blocks; `header_only` stops after line 1. Fails on read errors and on a last line that
// has no '\n'.
void ForEachLine(const std::string& path, bool header_only,
                 const std::function<void(long, std::string_view)>& line) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) Fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::string pending;  // the start of a line that continues in the next block
  std::vector<char> buf(1 << 20);
  long number = 0;
  bool stop = false;
  while (!stop) {
    const ssize_t n = ::read(fd, buf.data(), buf.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      const int err = errno;
      ::close(fd);
      Fail(path, std::string("read error: ") + std::strerror(err));
    }
    if (n == 0) break;
    std::string_view block(buf.data(), static_cast<std::size_t>(n));
    for (std::size_t nl; !stop && (nl = block.find('\n')) != std::string_view::npos;) {
      if (pending.empty()) {
        line(++number, block.substr(0, nl));
      } else {
        pending.append(block.substr(0, nl));
        line(++number, pending);
        pending.clear();
      }
      block.remove_prefix(nl + 1);
      stop = header_only;
    }
    if (!stop) pending.append(block);
  }
  ::close(fd);
  if (number == 0 && pending.empty()) Fail(path, "is empty (no header row)");
  if (!stop && !pending.empty()) {
    Fail(path, "line " + std::to_string(number + 1) +
                   " has no end-of-line: the file is cut short (disk full, or its writer "
                   "was stopped)");
  }
}

bool Blank(std::string_view line) { return line.find_first_not_of(" \t\r") == line.npos; }

// The offsets at which the fields of `line` begin.
void FieldStarts(std::string_view line, std::vector<std::size_t>* starts) {
  starts->assign(1, 0);
  for (std::size_t i = 0; i < line.size(); ++i) {
    if (line[i] == ',') starts->push_back(i + 1);
  }
}

void CheckFieldCount(const std::string& path, long number, std::size_t fields,
                     std::size_t columns) {
  if (fields == columns) return;
  Fail(path, "line " + std::to_string(number) + " has " + std::to_string(fields) +
                 " fields, the header has " + std::to_string(columns) +
                 " (a damaged or cut-short file)");
}

}  // namespace

std::string TrimCsvField(std::string s) {
  const auto not_space = [](unsigned char c) { return !std::isspace(c); };
  s.erase(s.begin(), std::find_if(s.begin(), s.end(), not_space));
  s.erase(std::find_if(s.rbegin(), s.rend(), not_space).base(), s.end());
  if (s.size() >= 2 && s.front() == '"' && s.back() == '"') s = s.substr(1, s.size() - 2);
  return s;
}

std::vector<std::string> SplitCsvHeader(const std::string& line) {
  std::vector<std::string> names;
  std::stringstream ss(line);
  std::string name;
  while (std::getline(ss, name, ',')) names.push_back(TrimCsvField(name));
  return names;
}

CsvShape InspectCsvFile(const std::string& path) {
  CsvShape shape;
  std::vector<std::size_t> starts;
  ForEachLine(path, false, [&](long number, std::string_view line) {
    if (number == 1) {
      shape.columns = SplitCsvHeader(std::string(line));
      return;
    }
    if (Blank(line)) return;
    FieldStarts(line, &starts);
    CheckFieldCount(path, number, starts.size(), shape.columns.size());
    ++shape.rows;
  });
  if (shape.rows == 0) Fail(path, "has a header but no data rows");
  return shape;
}

std::vector<std::string> ReadCsvHeader(const std::string& path) {
  std::vector<std::string> header;
  ForEachLine(path, true,
              [&](long, std::string_view line) { header = SplitCsvHeader(std::string(line)); });
  return header;
}

std::vector<std::vector<double>> ReadCsvColumns(const std::string& path,
                                                const std::vector<std::string>& columns) {
  std::vector<std::string> header;
  std::vector<std::size_t> index;
  std::vector<std::vector<double>> values(columns.size());
  std::vector<std::size_t> starts;
  std::string field;
  ForEachLine(path, false, [&](long number, std::string_view line) {
    if (number == 1) {
      header = SplitCsvHeader(std::string(line));
      for (const std::string& c : columns) {
        const auto it = std::find(header.begin(), header.end(), c);
        if (it == header.end()) Fail(path, "column '" + c + "' not found in the header");
        index.push_back(static_cast<std::size_t>(it - header.begin()));
      }
      return;
    }
    if (Blank(line)) return;
    FieldStarts(line, &starts);
    CheckFieldCount(path, number, starts.size(), header.size());
    for (std::size_t k = 0; k < index.size(); ++k) {
      const std::size_t begin = starts[index[k]];
      const std::size_t end = index[k] + 1 < starts.size() ? starts[index[k] + 1] - 1 : line.size();
      field = TrimCsvField(std::string(line.substr(begin, end - begin)));
      char* stop = nullptr;
      const double x = field.empty() ? NAN : std::strtod(field.c_str(), &stop);
      if (!field.empty() && *stop != '\0') {
        Fail(path, "line " + std::to_string(number) + ", column '" + columns[k] + "': '" + field +
                       "' is not a number");
      }
      values[k].push_back(x);
    }
  });
  if (values.empty() || values.front().empty()) Fail(path, "has a header but no data rows");
  return values;
}

}  // namespace adrc
