# tests/fuzz: libFuzzer harnesses (README.md).
#
# Every harness is one file defining LLVMFuzzerTestOneInput. In every build it is also linked with
# corpus_replay_main.cpp into <target>_replay, which runs the committed corpus
# (corpus/<target>/) through it: ctest fuzz_corpus.<target>, label "fuzz". With DERAIL_FUZZ (the
# `fuzz` preset) it is linked with libFuzzer too, into bin/fuzz/<target>: tests/fuzz/run-fuzzers.sh
# runs those. A harness whose libraries are not in this build (the sanitizer preset has no track,
# HIL or profile CSV reader) is not added.
set(DERAIL_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})

# derail_fuzz_target(NAME LIBS lib ...)
function(derail_fuzz_target name)
  cmake_parse_arguments(F "" "" "LIBS" ${ARGN})
  foreach(lib ${F_LIBS})
    if(NOT TARGET ${lib})
      return()  # not in this build
    endif()
  endforeach()
  add_executable(${name}_replay ${DERAIL_FUZZ_DIR}/${name}.cpp ${DERAIL_FUZZ_DIR}/corpus_replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${F_LIBS})
  target_include_directories(${name}_replay PRIVATE ${DERAIL_FUZZ_DIR})
  set_target_properties(${name}_replay PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/fuzz)
  add_test(NAME fuzz_corpus.${name} COMMAND ${name}_replay ${DERAIL_FUZZ_DIR}/corpus/${name})
  set_tests_properties(fuzz_corpus.${name} PROPERTIES LABELS fuzz TIMEOUT 300
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1;UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1")
  if(DERAIL_FUZZ)
    add_executable(${name} ${DERAIL_FUZZ_DIR}/${name}.cpp)
    target_link_libraries(${name} PRIVATE ${F_LIBS})
    target_include_directories(${name} PRIVATE ${DERAIL_FUZZ_DIR})
    target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin/fuzz)
  endif()
endfunction()

# The two line/frame targets (also built straight from sources by run-fuzzers.sh: fuzz_smoke).
derail_fuzz_target(can_frame_decode_fuzz LIBS derail_can)
derail_fuzz_target(candump_line_fuzz LIBS derail_candump_line)
# The programs' file readers.
derail_fuzz_target(replay_log_fuzz LIBS derail_linux_port derail_candump derail_can derail_files)
derail_fuzz_target(monitor_config_fuzz LIBS derail_monitor_config derail_files)
derail_fuzz_target(curving_map_fuzz LIBS derail_linux_port derail_monitor_core)
derail_fuzz_target(settings_block_fuzz LIBS derail_monitor_core)
derail_fuzz_target(contact_table_fuzz LIBS derail_vehicle_data derail_contact_geometry derail_model)
derail_fuzz_target(profile_csv_fuzz LIBS derail_profiles)
derail_fuzz_target(irregularity_csv_fuzz LIBS derail_track)
derail_fuzz_target(scenario_toml_fuzz LIBS derail_hil)

# libFuzzer smoke run: the two line/frame targets for 20 s each, built by
# tests/fuzz/run-fuzzers.sh with clang++ and libFuzzer straight from their sources (not from these
# CMake targets). Registered in plain builds only: it builds its own ASan/UBSan binaries, so
# registering it in the DERAIL_SANITIZE build too would only run it twice in CI. Label "fuzz".
if(NOT DERAIL_SANITIZE AND NOT DERAIL_FUZZ)
  add_test(NAME fuzz_smoke COMMAND ${CMAKE_SOURCE_DIR}/tests/fuzz/run-fuzzers.sh 20)
  set_tests_properties(fuzz_smoke PROPERTIES
    LABELS fuzz
    TIMEOUT 300
    # Binaries, corpus copies, logs and reproducers under this build tree.
    ENVIRONMENT "FUZZ_BUILD_DIR=${CMAKE_CURRENT_BINARY_DIR}/work;FUZZ_TARGETS=can_frame_decode_fuzz candump_line_fuzz")
endif()
