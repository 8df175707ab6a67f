#pragma once
// Reading the CSV files the figures are drawn from (trace.csv, compare's figure-data, the data
// files the figures write): a header row of column names, then rows of numbers separated by
// ','. These are our own files, so anything else means a damaged one (cut short by a full disk
// or a kill, or edited) and is refused with an error naming the file and the line:
//   - a file that cannot be opened or read (the system's reason), or that is empty;
//   - a data row whose number of fields differs from the header's;
//   - a last line without its '\n' (a file cut short);
//   - no data row.
// Blank lines are skipped. Values are parsed with strtod ("nan", "inf" included); an empty
// field reads as NaN; a field that is not a number is an error (ReadCsvColumns).

#include <string>
#include <vector>

namespace adrc {

/// `s` without leading and trailing blanks and without one pair of enclosing double quotes.
std::string TrimCsvField(std::string s);

/// The names of a header line, each trimmed of blanks and of one pair of double quotes.
std::vector<std::string> SplitCsvHeader(const std::string& line);

/// A CSV file's header names and number of data rows, its structure checked as above.
struct CsvShape {
  std::vector<std::string> columns;
  long rows = 0;
};

/// Reads and checks the whole file (see above). Throws std::runtime_error naming the file.
CsvShape InspectCsvFile(const std::string& path);

/// The header names of the CSV file at `path`. Throws std::runtime_error naming the file when
/// it cannot be read or is empty.
std::vector<std::string> ReadCsvHeader(const std::string& path);

/// The values of `columns` (in that order), one vector per column, over every data row. Throws
/// std::runtime_error naming the file (and the line, the column) when a column is not in the
/// header or the file is damaged (see above).
std::vector<std::vector<double>> ReadCsvColumns(const std::string& path,
                                                const std::vector<std::string>& columns);

}  // namespace adrc
