# The `derail` executable: one file per subcommand's options (CLI11), the work in the libraries.
# The product's subcommands (monitor, replay, config, map) are in every build; the offline tools'
# (simulate, params, sweep, critical-speed, report, profile, replay --plot) only with
# DERAIL_OFFLINE_TOOLS; monitor (SocketCAN, DDS) not in replay-only cross builds.
# derail-map-build: `derail map build` alone (scripts/regenerate-builtin-map.sh runs it for the
# committed built-in map).
# derail_cli_checks: the option checks and the exit statuses every program shares (CLI errors 2,
# a failed write to standard output 1); derail-hil and tools/profiles' options use it too.
add_library(derail_cli_checks STATIC cli_checks.cpp)
target_include_directories(derail_cli_checks PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_cli_checks PUBLIC CLI11::CLI11 PRIVATE fmt::fmt)
# map_cli.cpp is compiled once for both programs.
add_library(derail_map_cli OBJECT map_cli.cpp)
target_link_libraries(derail_map_cli PUBLIC derail_map_builder derail_cli_checks CLI11::CLI11)
set(DERAIL_CLI_SOURCES derail_main.cpp $<TARGET_OBJECTS:derail_map_cli> replay_cli.cpp config_cli.cpp)
if(NOT DERAIL_REPLAY_ONLY)
  list(APPEND DERAIL_CLI_SOURCES monitor_cli.cpp)
endif()
if(DERAIL_OFFLINE_TOOLS)
  list(APPEND DERAIL_CLI_SOURCES simulate_cli.cpp analysis_cli.cpp profile_cli.cpp)
endif()
add_executable(derail ${DERAIL_CLI_SOURCES})
target_link_libraries(derail PRIVATE derail_linux_port derail_map_builder derail_files derail_cli_checks CLI11::CLI11 fmt::fmt)
if(DERAIL_OFFLINE_TOOLS)
  target_link_libraries(derail PRIVATE derail_tools derail_profile_cli)
  target_compile_definitions(derail PRIVATE DERAIL_OFFLINE_TOOLS=1)
endif()
if(DERAIL_REPLAY_ONLY)
  target_compile_definitions(derail PRIVATE DERAIL_REPLAY_ONLY=1)
endif()

add_executable(derail-map-build map_build_main.cpp $<TARGET_OBJECTS:derail_map_cli>)
target_link_libraries(derail-map-build PRIVATE derail_map_builder derail_cli_checks CLI11::CLI11)
# CLI11 is header-only and heavy: parsed once for both programs.
add_library(derail_cli_pch OBJECT pch_anchor.cpp)
target_link_libraries(derail_cli_pch PRIVATE CLI11::CLI11)
target_precompile_headers(derail_cli_pch PRIVATE <CLI/CLI.hpp>)
target_precompile_headers(derail REUSE_FROM derail_cli_pch)
target_precompile_headers(derail-map-build REUSE_FROM derail_cli_pch)
target_precompile_headers(derail_map_cli REUSE_FROM derail_cli_pch)
# The programs a user runs lie side by side in <build>/bin/ (derail-hil finds derail there).
set_target_properties(derail derail-map-build PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
