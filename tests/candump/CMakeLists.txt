# Tests of the candump lines, streams, reader and writer (derail_candump_line, derail_candump): label "candump".
derail_add_gtest(derail_candump_test
  SOURCES line_parser_test.cpp line_errors_test.cpp round_trip_test.cpp log_reader_test.cpp
          log_writer_test.cpp can_frame_conversion_test.cpp line_fuzz_test.cpp frame_stream_test.cpp
          clock_rule_test.cpp
  LIBS derail_candump
  LABELS candump)
# GCC 12 at -O3 reports a false -Warray-bounds inside std::string's copy (char_traits.h) in
# log_reader_test.cpp when <string> comes from the precompiled header: this file is compiled
# without it rather than with the warning relaxed.
set_source_files_properties(log_reader_test.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)

# Interop oracle: Debian python3-can reads our logs and writes logs we read.
add_executable(candump_oracle_tool candump_oracle_tool.cpp)
target_link_libraries(candump_oracle_tool PRIVATE derail_candump)
add_test(NAME candump.oracle_python_can
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_can_oracle.py
          --tool $<TARGET_FILE:candump_oracle_tool>)
set_tests_properties(candump.oracle_python_can PROPERTIES LABELS candump TIMEOUT 120)

# Interop oracle: can-utils' parser (log2asc) reads the same frames from the same logs.
add_test(NAME candump.oracle_can_utils
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/can_utils_oracle.py
          --tool $<TARGET_FILE:candump_oracle_tool>)
set_tests_properties(candump.oracle_can_utils PROPERTIES LABELS candump TIMEOUT 120 SKIP_RETURN_CODE 77)

if(NOT DERAIL_SANITIZE)
  # Replaces malloc for the whole binary: incompatible with ASan, so only in plain builds.
  derail_add_gtest(candump_no_heap_test SOURCES candump_no_heap_test.cpp ${CMAKE_SOURCE_DIR}/tests/support/alloc_guard.cpp
                   LIBS derail_candump LABELS candump)
endif()
