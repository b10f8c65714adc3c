// derail-validation-report DATA_DIR REPORT.md [FIGURE_DIR]: runs every validation case (the
// functions the validation tests call) and writes the report, whole or not at all, and the figures
// (gnuplot) into FIGURE_DIR, referenced from the report relative to its folder. Exit 0 when every
// group passes, 1 when one fails (the report is written either way), 2 for bad arguments.
#include <fmt/format.h>

#include <filesystem>

#include "derail/files/atomic_file.hpp"
#include "validation_cases.hpp"

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    fmt::print(stderr, "usage: derail-validation-report DATA_DIR REPORT.md [FIGURE_DIR]\n");
    return 2;
  }
  const std::string data = argv[1], report = argv[2];
  const std::vector<derail::validation::CaseResult> cases = derail::validation::all_cases(data);
  std::string figure_rel = "validation";
  if (argc == 4) {
    const std::filesystem::path fig = argv[3];
    std::error_code ec;
    std::filesystem::create_directories(fig, ec);
    figure_rel = std::filesystem::relative(fig, std::filesystem::absolute(report).parent_path()).generic_string();
    if (const std::string e = derail::validation::write_figures(cases, fig.string()); !e.empty()) {
      fmt::print(stderr, "derail-validation-report: {}\n", e);
      return 1;
    }
  }
  if (const std::string e =
          derail::files::write_file_atomically(report, derail::validation::report_markdown(cases, figure_rel));
      !e.empty()) {
    fmt::print(stderr, "derail-validation-report: {}\n", e);
    return 1;
  }
  bool pass = true;
  for (const auto& c : cases) pass = pass && c.pass();
  fmt::print("{}: {} cases, {}\n", report, cases.size(), pass ? "every group passes" : "a group fails");
  return pass ? 0 : 1;
}
