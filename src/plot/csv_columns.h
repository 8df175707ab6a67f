#pragma once
// Reading named numeric columns of a CSV file with a header row (trace.csv, compare's
// figure-data), for figures that derive their data in C++ (tracking_error.h). Fields are
// separated by ',' and parsed with strtod ("nan", "inf" included); an empty or unparsable field
// reads as NaN. Blank lines are skipped.

#include <string>
#include <vector>

namespace adrc {

/// `s` without leading and trailing blanks and without one pair of enclosing double quotes.
std::string TrimCsvField(std::string s);

/// The names of a header line, each trimmed of blanks and of one pair of double quotes.
std::vector<std::string> SplitCsvHeader(const std::string& line);

/// The header names of the CSV file at `path`. Throws std::runtime_error naming the file when
/// it cannot be read or is empty.
std::vector<std::string> ReadCsvHeader(const std::string& path);

/// The values of `columns` (in that order), one vector per column, over every data row. Throws
/// std::runtime_error naming the file and the column when a column is not in the header, or
/// the file when it cannot be read or has no data row.
std::vector<std::vector<double>> ReadCsvColumns(const std::string& path,
                                                const std::vector<std::string>& columns);

}  // namespace adrc
