#pragma once
// How a table reader is entered: its parse runs on text (or on a file read whole), and an
// exception out of it becomes a failure naming the source, never an escape.
#include <new>
#include <string>
#include <string_view>

#include "derail/csv/numeric_csv.hpp"

namespace derail::csv {

// `parse(text, source)` returns the reader's result, `fail(message)` its failure.
template <class Parse, class Fail>
auto parse_guarded(std::string_view text, std::string_view source, Parse parse, Fail fail)
    -> decltype(parse(text, source)) {
  try {
    return parse(text, source);
  } catch (const std::bad_alloc&) {
    return fail(std::string(source) + ": out of memory");
  } catch (...) {
    return fail(std::string(source) + ": unexpected error");
  }
}

// The same on the file at `path`; a file that cannot be read is the failure read_text_file names.
template <class Parse, class Fail>
auto load_guarded(const std::string& path, Parse parse, Fail fail) -> decltype(parse(std::string_view{}, path)) {
  try {
    const TextFile file = read_text_file(path);
    if (!file.ok) return fail(file.error);
    return parse(file.text, path);
  } catch (const std::bad_alloc&) {
    return fail(path + ": out of memory");
  } catch (...) {
    return fail(path + ": unexpected error");
  }
}

}  // namespace derail::csv
