#pragma once
/// @file
/// A small reader of comma-separated tables (RFC 4180 quoting: fields may be double-quoted, "" an escaped
/// quote), for the shipped data (core/shipped_data.hpp) and user tables. Lines starting with '#' are
/// comments and blank lines are skipped; the first other line is the header.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace manikin {

/// Splits one CSV record into its fields (unquoted fields trimmed of blanks). `where` names the record in
/// the ParseError of an unterminated quoted field ("file.csv:12").
std::vector<std::string> split_csv_record(std::string_view line, const std::string& where);

/// Leading and trailing blanks (space, tab, CR, LF) removed.
std::string_view trim_blanks(std::string_view text);

/// A parsed table: its header and rows of text, each row as long as the header.
struct CsvTable {
  std::string origin;               ///< what the text is, for messages ("strength/anderson2007.csv")
  std::vector<std::string> header;  ///< the column names
  std::vector<std::vector<std::string>> rows;
  std::vector<std::size_t> lines;  ///< each row's line number in the text (1-based)

  /// The index of column `name`; throws ParseError naming the table and its columns when it has none.
  std::size_t column(std::string_view name) const;
  /// The cell of `row` in column `name`.
  const std::string& cell(std::size_t row, std::string_view name) const;
  /// The cell parsed as a number (all of it); throws ParseError naming the table, line, column and text.
  double number(std::size_t row, std::string_view name) const;
};

/// Parses CSV text (the format above); throws ParseError "origin:line: ..." for a row whose length is not
/// the header's, or text without a header.
CsvTable parse_csv(std::string_view text, std::string_view origin = "<text>");

}  // namespace manikin
