# libFuzzer smoke run: both fuzz targets for 20 s each, built by
# tests/fuzz/run-fuzzers.sh with clang++ and libFuzzer (not from these CMake targets).
# Registered in plain builds only: it builds its own ASan/UBSan binaries, so registering it in
# the DERAIL_SANITIZE build too would only run it twice in CI. Label "fuzz".
if(NOT DERAIL_SANITIZE)
  add_test(NAME fuzz_smoke COMMAND ${CMAKE_SOURCE_DIR}/tests/fuzz/run-fuzzers.sh 20)
  set_tests_properties(fuzz_smoke PROPERTIES
    LABELS fuzz
    TIMEOUT 300
    # Binaries, corpus copies, logs and reproducers under this build tree.
    ENVIRONMENT "FUZZ_BUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/work")
endif()
