#include "manikin/core/csv.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "manikin/core/error.hpp"

namespace manikin {

std::string_view trim_blanks(std::string_view s) {
  const char* ws = " \t\r\n";
  const auto b = s.find_first_not_of(ws);
  if (b == std::string_view::npos) return {};
  const auto e = s.find_last_not_of(ws);
  return s.substr(b, e - b + 1);
}

std::vector<std::string> split_csv_record(std::string_view line, const std::string& where) {
  std::vector<std::string> fields;
  std::string field;
  bool quoted = false, was_quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"') {
        if (i + 1 < line.size() && line[i + 1] == '"') {
          field += '"';
          ++i;
        } else {
          quoted = false;
        }
      } else {
        field += c;
      }
    } else if (c == '"' && trim_blanks(field).empty()) {
      quoted = was_quoted = true;
      field.clear();
    } else if (c == ',') {
      fields.emplace_back(was_quoted ? field : std::string(trim_blanks(field)));
      field.clear();
      was_quoted = false;
    } else {
      field += c;
    }
  }
  if (quoted) throw ParseError(where + ": unterminated quoted field");
  fields.emplace_back(was_quoted ? field : std::string(trim_blanks(field)));
  return fields;
}

std::size_t CsvTable::column(std::string_view name) const {
  for (std::size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  std::string columns;
  for (const auto& h : header) columns += (columns.empty() ? "" : ", ") + h;
  throw ParseError(origin + ": no column '" + std::string(name) + "'; its columns are " + columns);
}

const std::string& CsvTable::cell(std::size_t row, std::string_view name) const {
  return rows.at(row)[column(name)];
}

double CsvTable::number(std::size_t row, std::string_view name) const {
  const std::string& text = cell(row, name);
  const std::string where = origin + ":" + std::to_string(lines.at(row)) + ": " + std::string(name);
  if (text.empty()) throw ParseError(where + " is empty; a number is needed");
  // std::from_chars: the C locale's decimal point whatever the process's locale (strtod reads LC_NUMERIC)
  const char* first = text.data();
  if (*first == '+') ++first;  // from_chars takes no plus sign
  double value = 0.0;
  const auto [end, error] = std::from_chars(first, text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !std::isfinite(value))
    throw ParseError(where + " is '" + text + "', not a finite number");
  return value;
}

CsvTable parse_csv(std::string_view text, std::string_view origin_view) {
  CsvTable table;
  table.origin = std::string(origin_view);
  if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);  // UTF-8 byte-order mark
  std::size_t pos = 0, line_no = 0;
  while (pos < text.size()) {
    const auto end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = trim_blanks(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    if (line.empty() || line.front() == '#') continue;
    const std::string where = table.origin + ":" + std::to_string(line_no);
    auto fields = split_csv_record(line, where);
    if (table.header.empty()) {
      table.header = std::move(fields);
      continue;
    }
    if (fields.size() != table.header.size())
      throw ParseError(where + ": " + std::to_string(fields.size()) + " fields where the header has " +
                       std::to_string(table.header.size()));
    table.rows.push_back(std::move(fields));
    table.lines.push_back(line_no);
  }
  if (table.header.empty()) throw ParseError(table.origin + ": no header row (is the text empty?)");
  return table;
}

}  // namespace manikin
