# tests/cross: programs for the determinism check across targets (scripts/cross-check.sh).
# Hosted targets (x86-64, aarch64 under qemu-aarch64): model_golden_hash prints the golden-run
# hashes. Bare-metal Cortex-M7 (cmake/toolchains/cortex-m7.cmake): m7_one_tick (the footprint)
# and m7_golden_hash (the hashes through semihosting, under qemu-system-arm -M mps2-an500).
if(CMAKE_SYSTEM_NAME STREQUAL "Generic")
  set(link_script ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an500.ld)
  foreach(program m7_one_tick m7_golden_hash)
    string(REPLACE "m7_" "cortex_m7_" source ${program})
    add_executable(${program} ${source}_main.cpp cortex_m7_startup.cpp)
    set_target_properties(${program} PROPERTIES SUFFIX ".elf" LINK_DEPENDS ${link_script})
    target_link_libraries(${program} PRIVATE derail_model)
    target_compile_options(${program} PRIVATE -fno-exceptions -fno-rtti)
    # Our own start-up and layout; newlib-nano's libc and libm, nosys stubs for the unused syscalls.
    target_link_options(${program} PRIVATE -nostartfiles -T${link_script} --specs=nano.specs --specs=nosys.specs
                        -Wl,-Map=$<TARGET_FILE_DIR:${program}>/${program}.map)
  endforeach()
else()
  add_executable(model_golden_hash golden_hash_main.cpp)
  target_link_libraries(model_golden_hash PRIVATE derail_model)
endif()
