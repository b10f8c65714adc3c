# derail_linux_port: the monitor core on Linux. One driver for `derail monitor` and `derail
# replay`: configuration -> settings -> map -> core -> one loop body (monitor_loop.hpp) over a
# frame source and a clock (SocketCAN and CLOCK_MONOTONIC; a candump log and virtual time); the DDS
# bridge (an I/O thread and two lock-free rings); the real-time options.
# The monitor's configuration file and the settings it resolves to, alone: the map builder reads it
# too (without the built-in map, which it builds).
add_library(derail_monitor_config STATIC src/monitor_config.cpp)
target_include_directories(derail_monitor_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_monitor_config PUBLIC derail_dds_naming derail_monitor_core derail_vehicle_data derail_toml
                                            PRIVATE derail_files fmt::fmt tomlplusplus::tomlplusplus)

set(DERAIL_LINUX_PORT_SOURCES
  src/monitor_setup.cpp src/config_export_command.cpp
  src/process_clock.cpp src/replay_command.cpp src/pair_core.cpp)
if(NOT DERAIL_REPLAY_ONLY)  # SocketCAN and DDS: not in cross builds (scripts/cross-check.sh)
  list(APPEND DERAIL_LINUX_PORT_SOURCES src/tick_clock.cpp src/socketcan_port.cpp src/dds_port.cpp src/dds_bridge.cpp src/dds_samples.cpp src/realtime.cpp
       src/monitor_command.cpp)
endif()
find_package(Threads REQUIRED)
add_library(derail_linux_port STATIC ${DERAIL_LINUX_PORT_SOURCES})
target_include_directories(derail_linux_port PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_linux_port PUBLIC derail_monitor_config derail_monitor_core derail_builtin_map derail_candump
                                               derail_log_port derail_vector_log derail_clock Threads::Threads
                                        PRIVATE derail_files fmt::fmt)
if(NOT DERAIL_REPLAY_ONLY)
  target_link_libraries(derail_linux_port PUBLIC derail_socketcan derail_dds)
endif()
