#include "derail/tools/paper_figures.hpp"

#include <array>

namespace derail::tools {

namespace {

struct FigureRow {
  int number;
  const char* title;
  std::optional<model::VariedParameter> vary;
};

constexpr std::array<FigureRow, 5> kFigures{{
    {5, "Figure 5: linear and heuristic creep, R = 6000 m", std::nullopt},
    {6, "Figure 6: secondary lateral damping Csy soft/hard", model::VariedParameter::Csy},
    {7, "Figure 7: secondary vertical damping Csz soft/hard", model::VariedParameter::Csz},
    {8, "Figure 8: primary lateral stiffness Kpy soft/hard", model::VariedParameter::Kpy},
    {9, "Figure 9: primary vertical stiffness Kpz soft/hard", model::VariedParameter::Kpz},
}};

}  // namespace

std::optional<FigureSetup> paper_figure(int number) {
  for (const FigureRow& row : kFigures) {
    if (row.number != number) continue;
    FigureSetup f;
    f.number = number;
    f.title = row.title;
    f.plan.from_kmh = 150.0;
    f.plan.to_kmh = 600.0;
    f.plan.step_kmh = 25.0;
    f.plan.creep = "both";
    f.plan.vary = row.vary;
    f.track.radius_m = 6000.0;
    f.track.cant_mm = 0.0;
    return f;
  }
  return std::nullopt;
}

}  // namespace derail::tools
