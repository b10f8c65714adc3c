// m7_one_tick: the smallest useful firmware image for the footprint: one Vehicle (default
// parameters, heuristic creep) in static storage, one 5 ms tick at the golden-run input. Its
// arm-none-eabi-size is the model's flash and RAM cost on a Cortex-M7.
#include "model_golden_run.hpp"

namespace {
derail::model::Vehicle vehicle{derail::cross::golden_params(derail::model::CreepLaw::heuristic)};
}

extern "C" int program_main() {
  derail::cross::set_golden_initial_state(vehicle);
  const derail::model::TickOutput& out = vehicle.step(derail::cross::golden_track_input());
  // Exit status 0 only for a finite, loaded leading wheel: the tick really ran.
  return out.wheel[0].Q_N > 0.0 ? 0 : 1;
}
