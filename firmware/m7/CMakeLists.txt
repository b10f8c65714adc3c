# firmware/m7: the bare-metal Cortex-M7 port of the monitor (README.md). On a host build only the
# CAN driver is built, for its unit test against a register block in memory (tests/m7).
add_library(derail_m7_fdcan STATIC src/fdcan_port.cpp)
target_include_directories(derail_m7_fdcan PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_m7_fdcan PUBLIC derail_monitor_core derail_can derail_ring)
target_compile_options(derail_m7_fdcan PRIVATE -fno-exceptions -fno-rtti)
if(NOT CMAKE_SYSTEM_NAME STREQUAL "Generic")
  return()
endif()

# The start-up code and the layout every bare-metal program of the project links with.
set(DERAIL_M7_LINKER_SCRIPT ${CMAKE_CURRENT_SOURCE_DIR}/startup/mps2_an500.ld CACHE INTERNAL "")
add_library(derail_m7_startup OBJECT startup/cortex_m7_startup.cpp)
target_include_directories(derail_m7_startup PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_options(derail_m7_startup PRIVATE -fno-exceptions -fno-rtti)

# derail_m7_executable(NAME SOURCES...): a bare-metal program (NAME.elf and NAME.map): our start-up
# and layout, newlib-nano's libc and libm, nosys stubs for what nothing should call (the scripts
# check that no heap function is linked).
function(derail_m7_executable name)
  add_executable(${name} ${ARGN} $<TARGET_OBJECTS:derail_m7_startup>)
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${DERAIL_M7_LINKER_SCRIPT})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/include)
  target_compile_options(${name} PRIVATE -fno-exceptions -fno-rtti)
  target_link_options(${name} PRIVATE -nostartfiles -T${DERAIL_M7_LINKER_SCRIPT} --specs=nano.specs --specs=nosys.specs
                      -Wl,-Map=$<TARGET_FILE_DIR:${name}>/${name}.map)
endfunction()

if(NOT TARGET derail_builtin_map)
  return()  # no built-in map in this build: the programs below need it
endif()

# The image's parts: start-up checks, the tick clock, the semihosting log port, the MPS2 watchdog.
add_library(derail_m7 STATIC src/monitor_start.cpp src/systick_clock.cpp src/semihosting_log_port.cpp
                             src/mps2_watchdog.cpp)
target_include_directories(derail_m7 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_m7 PUBLIC derail_m7_fdcan derail_log_port derail_monitor_core derail_builtin_map)
target_compile_options(derail_m7 PRIVATE -fno-exceptions -fno-rtti)

# derail-m7: the monitor replaying a candump log through semihosting (scripts/m7-replay.sh). Each
# program links one core file (include/derail/m7/image_core.hpp): core_alone.cpp, the monitor alone.
derail_m7_executable(derail-m7 src/replay_image_main.cpp src/core_alone.cpp)
target_link_libraries(derail-m7 PRIVATE derail_m7)
# derail-m7-model-reset: a test image, never shipped (tests/m7/model_fault_test.sh): derail-m7 with
# the core's tick replaced by the one with the test hook and its schedule of forced model resets
# (firmware/monitor: derail_monitor_test_reset_schedule, whose objects are linked in front of the
# core's archive). Built on request only.
derail_m7_executable(derail-m7-model-reset src/replay_image_main.cpp src/core_alone.cpp)
target_link_libraries(derail-m7-model-reset PRIVATE derail_monitor_test_reset_schedule derail_m7)
set_target_properties(derail-m7-model-reset PROPERTIES EXCLUDE_FROM_ALL TRUE)
# derail-m7-watchdog-stall: a test image, never shipped (tests/m7/watchdog_test.sh): derail-m7 with
# the arguments stall=TICK stall_us=US that make one tick spin past its deadline. On request only.
derail_m7_executable(derail-m7-watchdog-stall src/replay_image_main.cpp src/core_alone.cpp)
target_link_libraries(derail-m7-watchdog-stall PRIVATE derail_m7)
target_compile_definitions(derail-m7-watchdog-stall PRIVATE DERAIL_M7_TEST_STALL=1)
set_target_properties(derail-m7-watchdog-stall PROPERTIES EXCLUDE_FROM_ALL TRUE)
# derail-m7-pair: derail-m7 that also runs as one channel of a two-channel pair (channel=a|b;
# core_pair.cpp: the master's and the checker's cores in its one monitor storage). On request only
# (scripts/cross-check.sh builds it on its own): whether it fits the RAM is the pair queues' size
# (README.md, "As one channel of a pair").
derail_m7_executable(derail-m7-pair src/replay_image_main.cpp src/core_pair.cpp)
target_link_libraries(derail-m7-pair PRIVATE derail_m7)
target_compile_definitions(derail-m7-pair PRIVATE DERAIL_M7_PAIR=1)
set_target_properties(derail-m7-pair PROPERTIES EXCLUDE_FROM_ALL TRUE)
# The board port, linked to prove it builds and fits (not run: qemu has no FDCAN).
derail_m7_executable(m7_board_stm32h743 boards/stm32h743_fdcan1.cpp src/core_alone.cpp)
target_link_libraries(m7_board_stm32h743 PRIVATE derail_m7)
