cmake_minimum_required(VERSION 3.25)
project(derail VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(DERAIL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DERAIL_BUILD_TESTS "Build the tests" ON)
option(DERAIL_BUILD_BENCHMARKS "Build the Google Benchmark executables" ON)
option(DERAIL_BARE_METAL "Build only the freestanding parts: the model, the CAN codec, candump lines, the monitor core, \
the log port (and, with the built-in map from DERAIL_BUILTIN_MAP_FILE and the Cortex-M7 toolchain, the firmware image): \
bare-metal targets and the cross-check's hosted reference" OFF)
option(DERAIL_REPLAY_ONLY "Build the model, CAN, candump, the monitor core, `derail replay` and `derail map` only: no DDS, \
SocketCAN, analysis commands or tests; fmt, CLI11, toml++ header-only (cross targets: scripts/cross-check.sh)" OFF)
option(DERAIL_OFFLINE_TOOLS "Build the offline tools (simulate, sweeps, figures, critical speed, report, wheel and rail \
profiles, track irregularities), their `derail` subcommands and tests, and the HIL harness; OFF: the product only \
(`derail` monitor, replay, config and map), as the sanitizer preset builds it" ON)
if(DERAIL_REPLAY_ONLY)
  set(DERAIL_OFFLINE_TOOLS OFF)
endif()
option(DERAIL_FUZZ "libFuzzer build (clang): every library with -fsanitize=fuzzer-no-link,address,undefined, the \
harnesses of tests/fuzz with -fsanitize=fuzzer (the `fuzz` preset; tests/fuzz/run-fuzzers.sh)" OFF)

# Bit-reproducible floating point: no FMA contraction, no fast-math, warnings are errors.
add_compile_options(-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion -Werror
                    -ffp-contract=off -fno-fast-math)
# Eigen: no approximate vectorised transcendental functions.
add_compile_definitions(EIGEN_FAST_MATH=0)
# GCC's stack usage (.su) and call graph (.ci) beside every object, for the Cortex-M7 image's static
# stack bound (scripts/m7_stack_bound.py); the generated code is the same with or without.
option(DERAIL_STACK_USAGE "GCC: write OBJ.su and OBJ.ci (-fstack-usage -fcallgraph-info=su)" OFF)
if(DERAIL_STACK_USAGE)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    message(FATAL_ERROR "DERAIL_STACK_USAGE needs GCC (-fcallgraph-info)")
  endif()
  add_compile_options(-fstack-usage -fcallgraph-info=su)
endif()

if(DERAIL_SANITIZE)
  # No vptr check: the freestanding libraries have no RTTI, and the check needs their typeinfo.
  # GCC 12's maybe-uninitialized analysis reports false positives inside libstdc++ (std::regex,
  # std::function) once ASan instruments optimised code; the release build keeps the warning.
  # (The asan preset compiles with clang, which has no such warning.)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all -fno-omit-frame-pointer
                      $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(DERAIL_SANITIZE=1)
endif()
if(DERAIL_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "DERAIL_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  if(DERAIL_SANITIZE)
    message(FATAL_ERROR "DERAIL_FUZZ brings its own sanitizers: leave DERAIL_SANITIZE off")
  endif()
  # Coverage instrumentation and ASan/UBSan on every library; the harnesses add -fsanitize=fuzzer
  # (libFuzzer's main) themselves (tests/fuzz/CMakeLists.txt). No vptr check: as DERAIL_SANITIZE.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_compile_definitions(DERAIL_FUZZ=1)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# The parts, bottom up; each folder's CMakeLists says what it may depend on.
add_subdirectory(model)            # the physics: freestanding
if(DERAIL_BARE_METAL)
  add_subdirectory(io/ring)
  add_subdirectory(io/can)
  add_subdirectory(io/candump)     # its freestanding line library only
  add_subdirectory(firmware/monitor)
  add_subdirectory(firmware/log_port)
  add_subdirectory(firmware/m7)    # the Cortex-M7 image (with a cross toolchain)
  add_subdirectory(tests/cross)  # the programs of scripts/cross-check.sh
  return()
endif()

if(DERAIL_REPLAY_ONLY)
  include(cmake/header_only_dependencies.cmake)
else()
  find_package(fmt REQUIRED)
  find_package(CLI11 REQUIRED)
  find_package(tomlplusplus REQUIRED)
endif()

add_subdirectory(io)               # wire formats and transports
add_subdirectory(vehicle_data)     # the host's vehicle data: parameter and contact-table files
add_subdirectory(track)            # track irregularities: an input of the map builder, tools and HIL
add_subdirectory(firmware)         # the product: the monitor core and its Linux port
add_subdirectory(tools)            # offline commands and the curving-map builder
add_subdirectory(cli)              # the `derail` executable
if(DERAIL_REPLAY_ONLY)
  add_subdirectory(tests/cross)  # the golden-hash program of scripts/cross-check.sh
  return()
endif()
# The HIL harness (the monitor as a black box on a bus) is a test tool: not in the sanitizer build,
# whose time goes to the product's code and the derail executable (README, Tests).
if(DERAIL_OFFLINE_TOOLS AND NOT DERAIL_SANITIZE)
  add_subdirectory(hil)
endif()

if(DERAIL_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
elseif(DERAIL_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)  # the harnesses alone (the fuzz preset has no other test)
endif()
