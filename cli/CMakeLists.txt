# The `derail` executable: one file per subcommand's options (CLI11), the work in the libraries.
# derail-map-build: `derail map build` alone, which the build runs to make the built-in map that
# `derail` contains.
# map_cli.cpp is compiled once for both programs.
add_library(derail_map_cli OBJECT map_cli.cpp)
target_link_libraries(derail_map_cli PUBLIC derail_tools CLI11::CLI11)
set(DERAIL_CLI_SOURCES derail_main.cpp $<TARGET_OBJECTS:derail_map_cli> replay_cli.cpp config_cli.cpp)
if(NOT DERAIL_REPLAY_ONLY)
  list(APPEND DERAIL_CLI_SOURCES simulate_cli.cpp analysis_cli.cpp monitor_cli.cpp profile_cli.cpp)
endif()
add_executable(derail ${DERAIL_CLI_SOURCES})
target_link_libraries(derail PRIVATE derail_linux_port derail_tools derail_files CLI11::CLI11 fmt::fmt)
if(NOT DERAIL_REPLAY_ONLY)
  target_link_libraries(derail PRIVATE derail_profile_cli)
endif()
if(DERAIL_REPLAY_ONLY)
  target_compile_definitions(derail PRIVATE DERAIL_REPLAY_ONLY=1)
endif()

add_executable(derail-map-build map_build_main.cpp $<TARGET_OBJECTS:derail_map_cli>)
target_link_libraries(derail-map-build PRIVATE derail_tools CLI11::CLI11)
# CLI11 is header-only and heavy: parsed once for both programs.
add_library(derail_cli_pch OBJECT pch_anchor.cpp)
target_link_libraries(derail_cli_pch PRIVATE CLI11::CLI11)
target_precompile_headers(derail_cli_pch PRIVATE <CLI/CLI.hpp>)
target_precompile_headers(derail REUSE_FROM derail_cli_pch)
target_precompile_headers(derail-map-build REUSE_FROM derail_cli_pch)
target_precompile_headers(derail_map_cli REUSE_FROM derail_cli_pch)
# The programs a user runs lie side by side in <build>/bin/ (derail-hil finds derail there).
set_target_properties(derail derail-map-build PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
