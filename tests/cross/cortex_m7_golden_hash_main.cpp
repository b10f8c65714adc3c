// m7_golden_hash: the model's golden-run hashes on the Cortex-M7, printed through semihosting in
// the form of model_golden_hash ("<file> <hash>"), under qemu-system-arm -M mps2-an500.
#include "derail/m7/semihosting.hpp"
#include "model_golden_run.hpp"

using namespace derail;

namespace {
// Static storage: a Vehicle is far larger than a comfortable bare-metal stack frame.
model::Vehicle heuristic_vehicle{cross::golden_params(model::CreepLaw::heuristic)};
model::Vehicle linear_vehicle{cross::golden_params(model::CreepLaw::linear)};

void print_hash(const char* golden_file, model::Vehicle& v) {
  char hex[17];
  cross::to_hex(cross::golden_run_hash(v), hex);
  m7::semihosting::write(golden_file);
  m7::semihosting::write(" ");
  m7::semihosting::write(hex);
  m7::semihosting::write("\n");
}
}  // namespace

extern "C" int program_main() {
  print_hash("model_60s_heuristic.fnv1a", heuristic_vehicle);
  print_hash("model_60s_linear.fnv1a", linear_vehicle);
  return 0;
}
