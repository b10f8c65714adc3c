# The monitor core is freestanding: its libraries' undefined symbols (the model's, the codec's and
# the core's, with the built-in map and the contact geometry with the built-in tables; the candump
# lines, the log port and the CAN driver that the Cortex-M7 image links with them) include no heap,
# no libm transcendental, no OS call, no exceptions. scripts/cross-check.sh runs the same check on
# the Cortex-M7 build of the same code.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(core_libs $<TARGET_FILE:derail_monitor_core> $<TARGET_FILE:derail_monitor_vocabulary> $<TARGET_FILE:derail_can> $<TARGET_FILE:derail_model>
              $<TARGET_FILE:derail_contact_geometry> $<TARGET_FILE:derail_builtin_contact> $<TARGET_FILE:derail_builtin_map>
              $<TARGET_FILE:derail_candump_line> $<TARGET_FILE:derail_log_port> $<TARGET_FILE:derail_m7_fdcan>)
# Not in sanitizer builds: the instrumentation itself calls the sanitizers' runtime.
if(NOT DERAIL_SANITIZE)
  add_test(NAME firmware_core_links_no_heap_libm_os_or_exceptions
           COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/core_symbols_check.py ${CMAKE_NM} ${core_libs})
  set_tests_properties(firmware_core_links_no_heap_libm_os_or_exceptions PROPERTIES LABELS firmware)
endif()

# The check itself must be able to fail: a library that needs malloc, sin and write.
add_library(forbidden_symbols STATIC forbidden_symbols.cpp)
add_test(NAME firmware_core_symbols_check_refuses_heap_libm_and_os
         COMMAND Python3::Interpreter ${CMAKE_CURRENT_SOURCE_DIR}/core_symbols_check.py ${CMAKE_NM}
                 $<TARGET_FILE:forbidden_symbols> ${core_libs})
set_tests_properties(firmware_core_symbols_check_refuses_heap_libm_and_os PROPERTIES LABELS firmware
                     PASS_REGULAR_EXPRESSION "FORBIDDEN:.*free: heap.*malloc: heap.*sin: libm transcendental.*write: OS call")
