#include "derail/tools/critical_speed_table.hpp"

#include <fmt/format.h>

#include "derail/model/parameter_sets.hpp"
#include "derail/tools/parallel_for.hpp"

namespace derail::tools {
namespace {

std::string nonlinear_text(const NonlinearCriticalSpeed& n) {
  switch (n.bound) {
    case NonlinearCriticalSpeed::Bound::found: return fmt::format("{:.0f}", n.speed_kmh);
    case NonlinearCriticalSpeed::Bound::below_search: return fmt::format("<{:.0f}", n.speed_kmh);
    case NonlinearCriticalSpeed::Bound::above_search: return fmt::format(">{:.0f}", n.speed_kmh);
  }
  return "?";
}

}  // namespace

std::vector<CriticalSpeedRow> critical_speed_table(const model::VehicleParams& base, const CriticalSpeedSearch& search,
                                                   int threads, const model::ContactGeometry* contact_table,
                                                   const std::function<void()>& job_done) {
  std::vector<std::pair<std::string, model::VehicleParams>> variants{{"nominal", base}};
  for (auto v : {model::VariedParameter::Kpz, model::VariedParameter::Kpy, model::VariedParameter::Csz,
                 model::VariedParameter::Csy}) {
    for (auto s : {model::Stiffness::soft, model::Stiffness::hard}) {
      model::VehicleParams p = base;
      model::apply_variant(p, v, s);
      variants.emplace_back(fmt::format("{}={}", model::to_string(v), model::to_string(s)), p);
    }
  }
  // Two jobs per variant (linear, nonlinear) so both cores stay busy.
  std::vector<CriticalSpeedRow> rows(variants.size());
  parallel_for(static_cast<int>(2 * variants.size()), threads, [&](int job) {
    const std::size_t i = static_cast<std::size_t>(job / 2);
    rows[i].variant = variants[i].first;
    if (job % 2 == 0) {
      // The linear analysis on the conical contact: the profile contact's centred state lies on
      // the hollow tread's two-point contact, a kink of its forces, where a Jacobian is not the
      // small-motion dynamics (docs/physics.md, 7).
      model::VehicleParams conical = variants[i].second;
      conical.contact_model = model::ContactModel::conical;
      rows[i].linear = linear_critical_speed(conical, search, contact_table);
    } else
      rows[i].nonlinear = nonlinear_critical_speed(variants[i].second, search, contact_table);
    if (job_done) job_done();
  });
  return rows;
}

std::string critical_speed_csv(const std::vector<CriticalSpeedRow>& rows) {
  std::string out =
      "variant,linear_critical_speed_kmh,hunting_frequency_hz,dominant_body,nonlinear_critical_speed_kmh\n";
  for (const auto& r : rows) {
    out +=
        fmt::format("{},{},{},{},{}\n", r.variant, r.linear.found ? fmt::format("{:.1f}", r.linear.speed_kmh) : "none",
                    r.linear.found ? fmt::format("{:.3f}", r.linear.frequency_hz) : "",
                    r.linear.found ? r.linear.dominant_body : "", nonlinear_text(r.nonlinear));
  }
  return out;
}

std::string critical_speed_text(const std::vector<CriticalSpeedRow>& rows, const CriticalSpeedSearch& search) {
  std::string out = fmt::format(
      "Critical hunting speed on straight track (search {:g}-{:g} km/h, resolution {:g} km/h; the linear one with\n"
      "the conical contact, the non-linear one with the vehicle's own)\n"
      "{:<10}  {:>17}  {:>9}  {:<10}  {:>22}\n",
      search.from_kmh, search.to_kmh, search.resolution_kmh, "variant", "linear (km/h)", "freq (Hz)", "mode body",
      "nonlinear (km/h)");
  for (const auto& r : rows) {
    out +=
        fmt::format("{:<10}  {:>17}  {:>9}  {:<10}  {:>22}\n", r.variant,
                    r.linear.found ? fmt::format("{:.1f}", r.linear.speed_kmh) : fmt::format("> {:g}", search.to_kmh),
                    r.linear.found ? fmt::format("{:.2f}", r.linear.frequency_hz) : "-",
                    r.linear.found ? r.linear.dominant_body : "-", nonlinear_text(r.nonlinear));
  }
  return out;
}

}  // namespace derail::tools
