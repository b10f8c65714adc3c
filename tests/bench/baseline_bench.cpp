// The fixed-size, allocation-free model against the naive baseline (tests/bench/naive/:
// dynamic Eigen, std::vector, LU per derivative, odeint dopri5 with step control), side by side in
// one executable so the speed-up is a ratio from one run. Same vehicle (with the conical contact,
// which the baseline implements), same scenario, same starting state. At the end the run prints naive/fixed time ratios
// of each pair. Counters: tick_s (CPU time per 5 ms tick), realtime_factor (simulated s per CPU s), allocs_per_tick
// (heap allocations, counted with a replaced malloc; not in sanitizer builds), derivs_per_tick (derivative
// evaluations), and for the naive model max_derivs_in_a_tick and rejected_per_tick (rejected adaptive steps).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <unistd.h>

#include "derail/model/parameter_sets.hpp"
#include "derail/model/physical_constants.hpp"
#include "derail/model/vehicle.hpp"
#include "naive/naive_vehicle_model.hpp"
#ifdef DERAIL_COUNT_ALLOCATIONS
#include "support/alloc_guard.hpp"
#endif

using namespace derail::model;
using derail::bench::NaiveIntegrator;
using derail::bench::NaiveVehicleModel;

namespace {

// The baseline implements the conical contact's vehicle.
derail::model::VehicleParams conical_vehicle() {
  derail::model::VehicleParams p = derail::model::default_high_speed_vehicle();
  p.contact_model = derail::model::ContactModel::conical;
  return p;
}

// Allocations inside a scope (0 where they cannot be counted).
class AllocationCount {
 public:
  std::size_t allocations() const {
#ifdef DERAIL_COUNT_ALLOCATIONS
    return guard_.allocations();
#else
    return 0;
#endif
  }

 private:
#ifdef DERAIL_COUNT_ALLOCATIONS
  derail::test::AllocGuard guard_;
#endif
};

// Scenarios (benchmark argument):
//  0 steady curve: R 6000 m, 150 mm cant, 300 km/h, heuristic creep, from the state settled for 10 s;
//  1 curve entry: a step from rest into R 1500 m, 150 mm cant at 300 km/h (flange contact, large
//    transients), restarted from rest every 2 s so every measurement sees the same mix;
//  2 low speed: the same step into R 500 m, 150 mm cant at 10 km/h, where the creep forces become
//    a stiff viscous contact (the case the lowest band's 8 sub-steps are sized for), restarted
//    every 2 s.
// Both models are checked to agree on these cases in naive_baseline_test.cpp.
struct Scenario {
  TrackInput input;
  VehicleState start;
  long restart_every_ticks;  // 0: never
};

TrackInput curve(double speed_kmh, double radius_m, double cant_m) {
  const double kappa = 1.0 / radius_m;
  return TrackInput::uniform(kmh_to_mps(speed_kmh), kappa, cant_angle_rad(cant_m, kappa));
}

const Scenario& scenario(int which) {
  static const Scenario steady = [] {
    Scenario s{curve(300.0, 6000.0, 0.15), VehicleState{}, 0};
    Vehicle v(conical_vehicle());
    for (int k = 0; k < 2000; ++k) v.step(s.input);
    s.start = v.state();
    return s;
  }();
  static const Scenario entry{curve(300.0, 1500.0, 0.15), VehicleState{}, 400};
  static const Scenario low_speed{curve(10.0, 500.0, 0.15), VehicleState{}, 400};
  return which == 0 ? steady : which == 1 ? entry : low_speed;
}

std::vector<double> to_vector(const StateVector& q) { return std::vector<double>(q.data(), q.data() + kStates); }

void tick_counters(benchmark::State& state, std::size_t allocations, double derivatives) {
  const double n = static_cast<double>(state.iterations());
  state.counters["tick_s"] = benchmark::Counter(n, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["realtime_factor"] = benchmark::Counter(Vehicle::kTick_s * n, benchmark::Counter::kIsRate);
  state.counters["allocs_per_tick"] = static_cast<double>(allocations) / n;
  state.counters["derivs_per_tick"] = derivatives / n;
}

}  // namespace

static void BM_Derivative_Fixed(benchmark::State& state) {
  const Scenario& s = scenario(0);
  const VehicleDynamics dyn(conical_vehicle());
  const TrackFrame frame = TrackFrame::from(s.input);
  const TickTerms terms = dyn.tick_terms(frame);  // once a tick, as Vehicle::step does
  StateVector xdot;
  AllocationCount count;
  for (auto _ : state) {
    dyn.derivative(terms, 0.0, s.start.q, xdot);
    benchmark::DoNotOptimize(xdot);
  }
  state.counters["allocs_per_call"] =
      static_cast<double>(count.allocations()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Derivative_Fixed);

static void BM_Derivative_Naive(benchmark::State& state) {
  const Scenario& s = scenario(0);
  const NaiveVehicleModel naive(conical_vehicle());
  const std::vector<double> x = to_vector(s.start.q);
  AllocationCount count;
  for (auto _ : state) {
    std::vector<double> xdot = naive.derivative(s.input, 0.0, x);
    benchmark::DoNotOptimize(xdot.data());
  }
  state.counters["allocs_per_call"] =
      static_cast<double>(count.allocations()) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Derivative_Naive);

static void BM_Tick_Fixed(benchmark::State& state) {
  const Scenario& s = scenario(static_cast<int>(state.range(0)));
  Vehicle v(conical_vehicle());
  v.set_state(s.start);
  long k = 0;
  AllocationCount count;
  for (auto _ : state) {
    if (s.restart_every_ticks > 0 && ++k % s.restart_every_ticks == 0) v.set_state(s.start);
    benchmark::DoNotOptimize(v.step(s.input));
  }
  tick_counters(
      state, count.allocations(),
      static_cast<double>(state.iterations()) * (4.0 * Vehicle::substeps_at(s.input.speed_mps) +
                                                 1.0));  // RK4 (the mid-tick sample is a first stage), outputs
}
BENCHMARK(BM_Tick_Fixed)->Arg(0)->Arg(1)->Arg(2)->ArgName("scenario");

static void tick_naive(benchmark::State& state, NaiveIntegrator integrator) {
  const Scenario& s = scenario(static_cast<int>(state.range(0)));
  NaiveVehicleModel naive(conical_vehicle(), integrator);
  const std::vector<double> start = to_vector(s.start.q);
  naive.set_state(start);
  long k = 0;
  const long long derivatives_before = naive.derivative_count(), rejected_before = naive.rejected_steps();
  AllocationCount count;
  long long most_derivatives = 0;  // the adaptive stepper's work varies from tick to tick
  for (auto _ : state) {
    if (s.restart_every_ticks > 0 && ++k % s.restart_every_ticks == 0) naive.set_state(start);
    const long long before = naive.derivative_count();
    benchmark::DoNotOptimize(naive.step(s.input).data());
    most_derivatives = std::max(most_derivatives, naive.derivative_count() - before);
  }
  const std::size_t allocations = count.allocations();
  state.counters["max_derivs_in_a_tick"] = static_cast<double>(most_derivatives);
  tick_counters(state, allocations, static_cast<double>(naive.derivative_count() - derivatives_before));
  state.counters["rejected_per_tick"] =
      static_cast<double>(naive.rejected_steps() - rejected_before) / static_cast<double>(state.iterations());
}

// What a user would write first: odeint's adaptive dopri5.
static void BM_Tick_Naive(benchmark::State& state) { tick_naive(state, NaiveIntegrator::adaptive_dopri5); }
BENCHMARK(BM_Tick_Naive)->Arg(0)->Arg(1)->Arg(2)->ArgName("scenario");

// The naive data handling alone: odeint's RK4 in the real model's sub-steps (its speed band's count).
static void BM_Tick_NaiveRk4(benchmark::State& state) { tick_naive(state, NaiveIntegrator::rk4_model_substeps); }
BENCHMARK(BM_Tick_NaiveRk4)->Arg(0)->Arg(1)->Arg(2)->ArgName("scenario");

namespace {

// The console output plus, at the end, the naive/fixed CPU-time ratio of every pair of benchmarks
// (BM_X_Naive... against BM_X_Fixed with the same arguments; the median when repeated).
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(OutputOptions options) : ConsoleReporter(options) {}

  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      const bool repeated = r.repetitions > 1;
      if (repeated && !(r.run_type == Run::RT_Aggregate && r.aggregate_name == "median")) continue;
      if (!repeated && r.run_type != Run::RT_Iteration) continue;
      const std::string& args = r.run_name.args;
      cpu_time_[r.run_name.function_name + (args.empty() ? "" : "/" + args)] = r.GetAdjustedCPUTime();
    }
    ConsoleReporter::ReportRuns(runs);
  }

  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const auto& [name, naive_time] : cpu_time_) {
      const std::size_t at = name.find("_Naive");
      if (at == std::string::npos) continue;
      std::string fixed_name = name;
      fixed_name.replace(at, name.find('/', at) == std::string::npos ? std::string::npos : name.find('/', at) - at,
                         "_Fixed");
      const auto fixed = cpu_time_.find(fixed_name);
      if (fixed == cpu_time_.end() || fixed->second <= 0.0) continue;
      std::printf("ratio %-32s naive/fixed CPU time = %.1f\n", name.c_str(), naive_time / fixed->second);
    }
    std::fflush(stdout);
  }

 private:
  std::map<std::string, double> cpu_time_;
};

}  // namespace

int main(int argc, char** argv) {
  // A display reporter given to RunSpecifiedBenchmarks bypasses --benchmark_format and
  // --benchmark_color: honour them here (other formats run without the ratio lines).
  bool console = true, color = isatty(STDOUT_FILENO) != 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a.rfind("--benchmark_format=", 0) == 0 && a != "--benchmark_format=console") console = false;
    if (a == "--benchmark_color=false" || a == "--benchmark_color=no") color = false;
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!console) {
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
  }
  RatioReporter reporter(color ? benchmark::ConsoleReporter::OO_ColorTabular : benchmark::ConsoleReporter::OO_Tabular);
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}
