#include "derail/csv/numeric_csv.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace derail::csv {
namespace {
bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
}  // namespace

std::string_view trim(std::string_view s) {
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> split_fields(std::string_view line, Separator separator) {
  std::vector<std::string_view> out;
  char sep = ',';
  if (separator == Separator::any) {
    sep = line.find(',') != std::string_view::npos ? ',' : line.find(';') != std::string_view::npos ? ';' : ' ';
  }
  if (sep == ' ') {
    std::size_t i = 0;
    while (i < line.size()) {
      while (i < line.size() && is_blank(line[i])) ++i;
      std::size_t j = i;
      while (j < line.size() && !is_blank(line[j])) ++j;
      if (j > i) out.push_back(line.substr(i, j - i));
      i = j;
    }
    return out;
  }
  std::size_t start = 0;
  while (true) {
    const std::size_t at = line.find(sep, start);
    out.push_back(trim(line.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start)));
    if (at == std::string_view::npos) return out;
    start = at + 1;
  }
}

bool LineReader::next(Line& line) {
  while (pos_ < text_.size()) {
    std::size_t end = text_.find('\n', pos_);
    if (end == std::string_view::npos) end = text_.size();
    const std::string_view t = trim(text_.substr(pos_, end - pos_));
    pos_ = end + 1;
    ++number_;
    if (t.empty() || t.front() == '#') continue;
    line.number = number_;
    line.text = t;
    line.fields = split_fields(t, separator_);
    return true;
  }
  return false;
}

bool parse_number(std::string_view field, double& out) {
  if (field.size() >= 2 && field[0] == '+' && field[1] != '-' && field[1] != '+') field.remove_prefix(1);
  if (field.empty()) return false;
  const char* first = field.data();
  const char* last = first + field.size();
  const auto [ptr, ec] = std::from_chars(first, last, out, std::chars_format::general);
  return ec == std::errc() && ptr == last && std::isfinite(out);
}

std::string where(std::string_view source, std::size_t line) {
  return std::string(source) + ":" + std::to_string(line) + ": ";
}

std::string parse_row(const Line& line, std::string_view source, std::span<const std::string_view> columns,
                      std::span<double> out, const RowErrors& errors) {
  const std::vector<std::string_view>& fields = line.fields;
  if (fields.size() != columns.size())
    return where(source, line.number) + std::string(errors.wrong_count) + std::to_string(fields.size());
  for (std::size_t i = 0; i < columns.size(); ++i) {
    if (!parse_number(fields[i], out[i]))
      return where(source, line.number) + "column " + std::to_string(i + 1) + " (" + std::string(columns[i]) +
             "): " + std::string(errors.bad_number) + " '" + std::string(fields[i]) + "'";
  }
  return {};
}

std::string format_number(double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

TextFile read_text_file(const std::string& path) {
  TextFile f;
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    f.error = path + ": cannot read: is a directory";
    return f;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    f.error = path + ": cannot open file";
    return f;
  }
  std::ostringstream buf;
  buf << in.rdbuf();
  if (in.bad()) {
    f.error = path + ": read error";
    return f;
  }
  f.ok = true;
  f.text = buf.str();
  return f;
}

}  // namespace derail::csv
