#pragma once
// The pieces every numeric text table of the project is read with (measured track geometry,
// measured wheel and rail profiles): lines numbered from 1, blank and '#' lines skipped, fields
// split and trimmed, numbers parsed strictly (the whole field, finite), and errors that start with
// "FILE:LINE: ". Each format keeps its own rules (columns, header, order) in its own reader.
#include <cstddef>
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
