# Cross toolchain: bare-metal Cortex-M7 with the double-precision FPU (Debian gcc-arm-none-eabi,
# newlib). Only the model builds here (-DDERAIL_MODEL_ONLY=ON); tests/cross adds the bare-metal
# programs (one tick, the golden hash under qemu-system-arm -M mps2-an500 with semihosting).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR cortex-m7)
set(CMAKE_C_COMPILER arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER arm-none-eabi-g++)
# No OS to link a test program against while CMake probes the compiler.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# fpv5-d16: hardware double precision (IEEE 754 binary64, round to nearest), so the model's
# double arithmetic is the same as on x86-64 and aarch64; hard-float ABI passes doubles in d-registers.
set(DERAIL_CORTEX_M7_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
# Each function and object in its own section so the linker keeps only what a program uses.
# -Wno-psabi: GCC notes an ABI change of 2017 (GCC 7.1) in passing std::span; nothing here mixes ABIs.
set(CMAKE_C_FLAGS_INIT "${DERAIL_CORTEX_M7_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_CXX_FLAGS_INIT "${DERAIL_CORTEX_M7_FLAGS} -ffunction-sections -fdata-sections -Wno-psabi")
set(CMAKE_EXE_LINKER_FLAGS_INIT "${DERAIL_CORTEX_M7_FLAGS} -Wl,--gc-sections")

set(CMAKE_FIND_ROOT_PATH /usr/lib/arm-none-eabi)
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE ONLY)

# Eigen is header-only and architecture-independent: the host's package serves every target.
set(Eigen3_DIR /usr/share/eigen3/cmake CACHE PATH "Eigen3Config.cmake of the host's libeigen3-dev")
