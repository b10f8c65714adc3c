# firmware/: the product. core/ is the monitor's tick, freestanding (no heap after construction,
# no exceptions, no OS, no I/O: it builds for a bare-metal Cortex-M7); log_port/ the replay of a
# candump log in virtual time that every port shares; linux/ is its Linux port (`derail monitor`
# and `derail replay`: one loop body, a frame source and a clock); m7/ the Cortex-M7 image (on a
# host only its CAN driver, for its test).
add_subdirectory(monitor)
add_subdirectory(log_port)
add_subdirectory(linux_port)
add_subdirectory(m7)
