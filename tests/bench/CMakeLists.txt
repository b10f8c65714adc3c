# Google Benchmark executables. Performance figures come from here, never from timed tests.
# Every executable has a *_smoke test (label bench): a short run so the benchmarks cannot rot (the
# figures of such a run mean little).
find_package(benchmark REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: odeint for the naive baseline

function(derail_add_bench_smoke name)
  add_test(NAME ${name}_smoke COMMAND ${name} --benchmark_min_time=0.01)
  set_tests_properties(${name}_smoke PROPERTIES LABELS bench)
endfunction()

# Model cost: one derivative, one 5 ms tick.
add_executable(model_bench model_bench.cpp)
target_link_libraries(model_bench PRIVATE derail_model benchmark::benchmark benchmark::benchmark_main)
derail_add_bench_smoke(model_bench)

# Prediction ahead: per-tick cost of the curving-map look-ups (on the built-in map).
add_executable(prediction_bench prediction_bench.cpp)
target_link_libraries(prediction_bench PRIVATE derail_monitor_core derail_builtin_map benchmark::benchmark benchmark::benchmark_main)
target_include_directories(prediction_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
derail_add_bench_smoke(prediction_bench)

# A whole monitor tick.
add_executable(monitor_bench monitor_bench.cpp)
target_link_libraries(monitor_bench PRIVATE derail_monitor_core derail_builtin_map benchmark::benchmark benchmark::benchmark_main)
target_include_directories(monitor_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
derail_add_bench_smoke(monitor_bench)

# CAN codec: encode + decode of every message, and one tick's frames.
add_executable(codec_bench codec_bench.cpp)
target_link_libraries(codec_bench PRIVATE derail_can benchmark::benchmark benchmark::benchmark_main)
derail_add_bench_smoke(codec_bench)

# The naive baseline of the model: dynamic Eigen, std::vector, odeint dopri5. Bench only.
file(GLOB DERAIL_NAIVE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/naive/*.cpp)
add_library(derail_naive_model STATIC ${DERAIL_NAIVE_SOURCES})
target_include_directories(derail_naive_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(derail_naive_model PUBLIC derail_model Boost::headers)

# It computes what the real model computes (label bench: it belongs to the baseline).
derail_add_gtest(naive_baseline_test SOURCES naive_baseline_test.cpp LIBS derail_naive_model LABELS bench)

# Fixed-size model against the naive baseline, side by side in one run (prints the ratios).
add_executable(baseline_bench baseline_bench.cpp)
target_link_libraries(baseline_bench PRIVATE derail_naive_model benchmark::benchmark)
if(NOT DERAIL_SANITIZE)
  # Counts allocations per tick by replacing malloc (incompatible with ASan).
  target_sources(baseline_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests/support/alloc_guard.cpp)
  target_compile_definitions(baseline_bench PRIVATE DERAIL_COUNT_ALLOCATIONS=1)
endif()
target_include_directories(baseline_bench PRIVATE ${CMAKE_SOURCE_DIR}/tests)
derail_add_bench_smoke(baseline_bench)

# ---------------------------------------------------------------------------------------------
# loop latency (helper H5)
# Wake-up latency of the monitor's 5 ms loop, cyclictest style (not Google Benchmark: it sleeps on
# absolute deadlines). `loop_latency --seconds 60 [--tick] [--load] [--priority 80] [--csv FILE]`.
add_executable(loop_latency loop_latency.cpp)
target_link_libraries(loop_latency PRIVATE derail_linux_port derail_clock CLI11::CLI11 fmt::fmt Threads::Threads)
target_precompile_headers(loop_latency REUSE_FROM derail_cli_pch)
target_include_directories(loop_latency PRIVATE ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME loop_latency_smoke COMMAND loop_latency --seconds 1 --tick)
set_tests_properties(loop_latency_smoke PROPERTIES LABELS bench)

# What DDS Security costs: loopback round trips, plain and secured, in one run (not Google
# Benchmark: real-time pacing). `dds_security_latency --samples 3000`; needs the test PKI
# (fixture dds_security_pki of tests/dds, or scripts/make-dds-security.sh DIR --domain 0-199).
if(TARGET dds_security_peer)
  add_executable(dds_security_latency dds_security_latency.cpp)
  target_link_libraries(dds_security_latency PRIVATE derail_dds derail_clock CLI11::CLI11 fmt::fmt)
  target_precompile_headers(dds_security_latency REUSE_FROM derail_cli_pch)
  target_include_directories(dds_security_latency PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  target_compile_definitions(dds_security_latency PRIVATE
                             DERAIL_DDS_SECURITY_PKI="${CMAKE_BINARY_DIR}/tests/dds/security_pki"
                             DERAIL_DDS_SECURITY_PEER="$<TARGET_FILE:dds_security_peer>")
  add_dependencies(dds_security_latency dds_security_peer)
  add_test(NAME dds_security_latency_smoke COMMAND dds_security_latency --samples 200)
  set_tests_properties(dds_security_latency_smoke PROPERTIES LABELS "bench;dds;security" TIMEOUT 120
                       FIXTURES_REQUIRED dds_security_pki)
endif()

# Two channels compared every tick: the record and its comparison, and a master's tick beside a
# plain tick.
add_executable(channel_bench channel_bench.cpp)
target_link_libraries(channel_bench PRIVATE derail_monitor_core benchmark::benchmark benchmark::benchmark_main)
derail_add_bench_smoke(channel_bench)
