# The Cortex-M7 port's host tests (label m7): the FDCAN driver against a register block and a
# message RAM in plain memory. The image itself runs under qemu-system-arm in scripts/cross-check.sh.
derail_add_gtest(m7_fdcan_port_test SOURCES fdcan_port_test.cpp LIBS derail_m7_fdcan LABELS m7)
# The image's static stack bound (scripts/m7_stack_bound.py, run by scripts/cross-check.sh) on
# synthetic call graphs: a known chain's sum, and the refusals (recursion, an indirect call without
# listed targets, dynamic stack, an unknown callee, a bound over the stack).
add_test(NAME m7_stack_bound_script COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stack_bound_test.py
                                            ${PROJECT_SOURCE_DIR})
set_tests_properties(m7_stack_bound_script PROPERTIES LABELS m7)
