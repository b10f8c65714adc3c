# Bus-level tests of the HIL harness (replayer, recorder, run_live) on a real vcan, through
# hil/vcan-run (natively, or in user-mode Linux). Labels "hil;vcan"; scripts/test.sh runs the vcan
# tests after all others, two at a time (timing).
# Sanitizer builds leave the whole harness out (tests/CMakeLists.txt); ASan binaries could not run
# in user-mode Linux anyway (hil/uml/README.md).
add_executable(hil_bus_live_vcan ${CMAKE_CURRENT_SOURCE_DIR}/bus_live_vcan.cpp)
target_link_libraries(hil_bus_live_vcan PRIVATE derail_hil GTest::gtest GTest::gtest_main)
target_compile_definitions(hil_bus_live_vcan PRIVATE DERAIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_test(NAME hil_bus_vcan
         COMMAND ${CMAKE_SOURCE_DIR}/hil/vcan-run --timeout 240 -- $<TARGET_FILE:hil_bus_live_vcan>
                 --gtest_filter=BusVcan.*)
set_tests_properties(hil_bus_vcan PROPERTIES LABELS "hil;vcan" TIMEOUT 300
                     ENVIRONMENT "DERAIL_HIL_WORK=${CMAKE_CURRENT_BINARY_DIR}/bus_vcan")
add_test(NAME hil_bus_live_monitor
         COMMAND ${CMAKE_SOURCE_DIR}/hil/vcan-run --timeout 240 -- $<TARGET_FILE:hil_bus_live_vcan>
                 --gtest_filter=BusLiveMonitor.*)
set_tests_properties(hil_bus_live_monitor PROPERTIES LABELS "hil;vcan" TIMEOUT 300
                     ENVIRONMENT "DERAIL_HIL_WORK=${CMAKE_CURRENT_BINARY_DIR}/bus_live_monitor;DERAIL_EXE=$<TARGET_FILE:derail>")
