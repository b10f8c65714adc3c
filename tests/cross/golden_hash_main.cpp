// model_golden_hash: prints the model's golden-run hashes in the form of tests/golden/*.fnv1a
// ("<file> <hash>"), for a hosted target (x86-64 natively, aarch64 under qemu-aarch64), and with
// --sizes the model's storage sizes. scripts/cross-check.sh compares the lines with the files.
#include <cstdio>
#include <cstring>

#include "model_golden_run.hpp"

using namespace derail;

namespace {
// Static storage: a Vehicle is several kB, and the same shape as on the bare-metal target.
model::Vehicle heuristic_vehicle{cross::golden_params(model::CreepLaw::heuristic)};
model::Vehicle linear_vehicle{cross::golden_params(model::CreepLaw::linear)};

void print_hash(const char* golden_file, model::Vehicle& v) {
  char hex[17];
  cross::to_hex(cross::golden_run_hash(v), hex);
  std::printf("%s %s\n", golden_file, hex);
}
}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "--sizes") == 0) {
    std::printf("sizeof(Vehicle) %zu B (state %zu, RK4 workspace %zu, dynamics %zu, output %zu)\n",
                sizeof(model::Vehicle), sizeof(model::VehicleState), sizeof(model::Rk4Workspace<model::kStates>),
                sizeof(model::VehicleDynamics), sizeof(model::TickOutput));
    return 0;
  }
  if (argc != 1) {
    std::fprintf(stderr, "usage: model_golden_hash [--sizes]\n");
    return 2;
  }
  print_hash("model_60s_heuristic.fnv1a", heuristic_vehicle);
  print_hash("model_60s_linear.fnv1a", linear_vehicle);
  return 0;
}
