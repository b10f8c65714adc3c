# derail_log_port: the monitor on a recorded bus, shared by every port that replays a candump log
# in virtual time (`derail replay`, the Cortex-M7 image): the source's rules and the output lines.
# Freestanding (-fno-exceptions -fno-rtti, no heap, no OS call).
add_library(derail_log_port STATIC src/log_port.cpp src/streamed_log.cpp)
target_include_directories(derail_log_port PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_log_port PUBLIC derail_monitor_core derail_candump_line)
target_compile_options(derail_log_port PRIVATE -fno-exceptions -fno-rtti)
