# hil/: the HIL harness. derail_hil: scenarios (TOML), input generator, expectations, bus
# replayer/recorder and the live runner; derail-hil: the command (src/derail_hil_main.cpp).
file(GLOB DERAIL_HIL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM DERAIL_HIL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/derail_hil_main.cpp)
add_library(derail_hil STATIC ${DERAIL_HIL_SOURCES})
target_include_directories(derail_hil PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_hil PUBLIC derail_clock derail_can derail_candump derail_vector_log derail_log_port derail_socketcan derail_dds derail_track derail_toml derail_files
                                        fmt::fmt tomlplusplus::tomlplusplus)
target_compile_definitions(derail_hil PRIVATE DERAIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/src/derail_hil_main.cpp)
  add_executable(derail-hil src/derail_hil_main.cpp)
  # The plot of each run in the verdict report is the tools' (as `derail replay --plot` draws it).
  target_link_libraries(derail-hil PRIVATE derail_hil derail_tools derail_progress derail_cli_checks CLI11::CLI11)
  target_precompile_headers(derail-hil REUSE_FROM derail_cli_pch)
  target_compile_definitions(derail-hil PRIVATE DERAIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endif()
if(TARGET derail-hil)
  set_target_properties(derail-hil PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()
