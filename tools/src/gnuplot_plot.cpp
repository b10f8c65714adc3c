#include "derail/tools/gnuplot_plot.hpp"

#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "derail/files/atomic_file.hpp"

namespace derail::tools {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string gp_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("''") : std::string(1, c);
  return q + "'";
}

}  // namespace

PlotResult run_gnuplot(const std::string& path, int width_px, int height_px, const std::string& script,
                       const std::vector<PlotData>& data, const std::string& font) {
  PlotResult r;
  const bool svg = ends_with(path, ".svg");
  const std::string font_spec = font.empty() ? std::string() : " font " + gp_quoted(font);
  std::string terminal;
  if (svg)
    terminal = fmt::format("svg size {},{} dynamic background rgb 'white'{}", width_px, height_px, font_spec);
  else if (ends_with(path, ".png"))
    terminal = fmt::format("pngcairo size {},{}{}", width_px, height_px, font_spec);
  else {
    r.message = fmt::format("--plot {}: the file must end in .svg or .png", path);
    return r;
  }
  if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    r.message =
        fmt::format("--plot {}: gnuplot is not installed (Debian: apt-get install gnuplot-nox); no plot written", path);
    return r;
  }
  char dir_template[] = "/tmp/derail-plot-XXXXXX";
  if (mkdtemp(dir_template) == nullptr) {
    r.message = fmt::format("--plot {}: cannot create a temporary directory for the plot", path);
    return r;
  }
  const std::string dir = dir_template;
  const std::string tmp_out = dir + (svg ? "/plot.svg" : "/plot.png");
  bool written = true;
  for (const PlotData& d : data) {
    std::ofstream f(dir + "/" + d.name, std::ios::binary);
    f << d.text;
    written = written && static_cast<bool>(f);
  }
  {
    std::ofstream f(dir + "/plot.gp");
    f << fmt::format("set terminal {}\nset output {}\n", terminal, gp_quoted(tmp_out)) << script;
    written = written && static_cast<bool>(f);
  }
  std::error_code ec;
  if (!written) {
    r.message = fmt::format("--plot {}: cannot write the plot's data in {}", path, dir);
    std::filesystem::remove_all(dir, ec);
    return r;
  }
  const int status = std::system(fmt::format("cd {} && gnuplot plot.gp 2>err.txt", gp_quoted(dir)).c_str());
  if (status != 0 || !std::filesystem::exists(tmp_out)) {
    std::ifstream e(dir + "/err.txt");
    std::string why((std::istreambuf_iterator<char>(e)), std::istreambuf_iterator<char>());
    r.message = fmt::format("--plot {}: gnuplot failed: {}", path, why);
  } else {
    std::ifstream plotted(tmp_out, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(plotted)), std::istreambuf_iterator<char>());
    if (const std::string e = files::write_file_atomically(path, bytes); !e.empty())
      r.message = fmt::format("--plot {}", e);
    else
      r.ok = true;
  }
  std::filesystem::remove_all(dir, ec);
  return r;
}

PlotResult plot_dq_against_speed(const std::string& path, const std::string& title, const std::string& y_label,
                                 const std::vector<PlotSeries>& series) {
  std::string script = fmt::format(
      "set title {}\nset xlabel 'speed (km/h)'\nset ylabel {}\n"
      "set grid\nset key top left box opaque\nset yrange [0:*]\n"
      "set arrow from graph 0, first 0.8 to graph 1, first 0.8 nohead dt 2 lc rgb 'orange'\n"
      "set arrow from graph 0, first 1.2 to graph 1, first 1.2 nohead dt 2 lc rgb 'red'\n"
      "set label 'flange-climb limit 0.8' at graph 0.70, first 0.83 tc rgb 'orange'\n"
      "set label 'quasi-static limit 1.2' at graph 0.70, first 1.23 tc rgb 'red'\n",
      gp_quoted(title), gp_quoted(y_label));
  script += "plot ";
  std::vector<PlotData> data;
  for (std::size_t i = 0; i < series.size(); ++i) {
    PlotData d{fmt::format("series{}.dat", i), {}};
    for (const auto& [x, y] : series[i].points) d.text += fmt::format("{:g} {:.6f}\n", x, y);
    script += fmt::format("{}{} using 1:2 with linespoints lw 2 pt 7 title {}", i == 0 ? "" : ", ", gp_quoted(d.name),
                          gp_quoted(series[i].title));
    data.push_back(std::move(d));
  }
  // The limit lines are drawn even when all values are far below them.
  script += ", 1.3 notitle with dots lc rgb 'white'\n";
  return run_gnuplot(path, 900, 600, script, data);
}

}  // namespace derail::tools
