#include "derail/tools/paper_figures.hpp"

namespace derail::tools {

std::optional<FigureSetup> paper_figure(int number) {
  FigureSetup f;
  f.number = number;
  f.plan.from_kmh = 150.0;
  f.plan.to_kmh = 600.0;
  f.plan.step_kmh = 25.0;
  f.plan.creep = "both";
  f.track.radius_m = 6000.0;
  f.track.cant_mm = 0.0;
  switch (number) {
    case 5: f.title = "Figure 5: linear and heuristic creep, R = 6000 m"; break;
    case 6:
      f.title = "Figure 6: secondary lateral damping Csy soft/hard";
      f.plan.vary = model::VariedParameter::Csy;
      break;
    case 7:
      f.title = "Figure 7: secondary vertical damping Csz soft/hard";
      f.plan.vary = model::VariedParameter::Csz;
      break;
    case 8:
      f.title = "Figure 8: primary lateral stiffness Kpy soft/hard";
      f.plan.vary = model::VariedParameter::Kpy;
      break;
    case 9:
      f.title = "Figure 9: primary vertical stiffness Kpz soft/hard";
      f.plan.vary = model::VariedParameter::Kpz;
      break;
    default: return std::nullopt;
  }
  return f;
}

}  // namespace derail::tools
