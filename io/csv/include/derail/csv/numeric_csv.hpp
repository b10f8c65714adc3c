#pragma once
// The pieces every numeric text table of the project is read with (measured track geometry,
// measured wheel and rail profiles): lines numbered from 1, blank and '#' lines skipped, fields
// split and trimmed, numbers parsed strictly (the whole field, finite), and errors that start with
// "FILE:LINE: ". Each format keeps its own rules (columns, header, order) in its own reader.
#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace derail::csv {

enum class Separator {
  comma,  // fields between commas
  any,    // ',' if the line has one, else ';', else runs of blanks
};

struct Line {
  std::size_t number = 0;                // 1-based
  std::string_view text;                 // trimmed
  std::vector<std::string_view> fields;  // trimmed
};

// The next line that is neither blank nor a '#' comment; false at the end of the text.
class LineReader {
 public:
  LineReader(std::string_view text, Separator separator) : text_(text), separator_(separator) {}
  bool next(Line& line);

 private:
  std::string_view text_;
  Separator separator_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

std::string_view trim(std::string_view s);
std::vector<std::string_view> split_fields(std::string_view line, Separator separator);
// The whole field as a finite number (a leading '+' allowed); false otherwise.
bool parse_number(std::string_view field, double& out);
// "FILE:LINE: ", the prefix of every error about a line.
std::string where(std::string_view source, std::size_t line);
// The wording of a reader's row errors (each format keeps its own: documents and tests quote it).
struct RowErrors {
  std::string_view wrong_count;  // followed by the count found: "expected 2 columns (y_mm, z_mm), found "
  std::string_view bad_number;   // "not a number"
};
// Every field of `line` as a number into `out`, one per name in `columns`. "" when all parse; else
// "FILE:LINE: <wrong_count>N" or "FILE:LINE: column I (NAME): <bad_number> 'TEXT'".
std::string parse_row(const Line& line, std::string_view source, std::span<const std::string_view> columns,
                      std::span<double> out, const RowErrors& errors);
// The shortest text that reads back as v.
std::string format_number(double v);

struct TextFile {
  bool ok = false;
  std::string text;
  std::string error;  // "FILE: reason"
};
// The whole file as text; a directory or an unreadable file is an error naming it.
TextFile read_text_file(const std::string& path);

}  // namespace derail::csv
