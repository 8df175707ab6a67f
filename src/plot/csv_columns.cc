#include "src/plot/csv_columns.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace adrc {

namespace {

std::ifstream OpenWithHeader(const std::string& path, std::vector<std::string>* header) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open CSV file '" + path + "': " + std::strerror(errno));
  std::string line;
  if (!std::getline(in, line)) {
    throw std::runtime_error("CSV file '" + path + "' is empty (no header row)");
  }
  *header = SplitCsvHeader(line);
  return in;
}

// The value of field `index` of a line whose fields begin at `starts`, NaN when absent or empty.
double FieldValue(const std::vector<const char*>& starts, std::size_t index) {
  if (index >= starts.size()) return NAN;
  char* end = nullptr;
  const double x = std::strtod(starts[index], &end);
  return end == starts[index] ? NAN : x;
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

std::vector<std::string> ReadCsvHeader(const std::string& path) {
  std::vector<std::string> header;
  OpenWithHeader(path, &header);
  return header;
}

std::vector<std::vector<double>> ReadCsvColumns(const std::string& path,
                                                const std::vector<std::string>& columns) {
  std::vector<std::string> header;
  std::ifstream in = OpenWithHeader(path, &header);
  std::vector<std::size_t> index;
  for (const std::string& c : columns) {
    const auto it = std::find(header.begin(), header.end(), c);
    if (it == header.end()) {
      throw std::runtime_error("column '" + c + "' not found in the header of CSV file '" + path +
                               "'");
    }
    index.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  std::vector<std::vector<double>> values(columns.size());
  std::string line;
  std::vector<const char*> starts;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    starts.assign(1, line.c_str());
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == ',') starts.push_back(line.c_str() + i + 1);
    }
    for (std::size_t k = 0; k < index.size(); ++k)
      values[k].push_back(FieldValue(starts, index[k]));
  }
  if (in.bad()) throw std::runtime_error("error reading CSV file '" + path + "'");
  if (values.empty() || values.front().empty()) {
    throw std::runtime_error("CSV file '" + path + "' has a header but no data rows");
  }
  return values;
}

}  // namespace adrc
