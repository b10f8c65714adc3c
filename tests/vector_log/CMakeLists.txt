# Vector ASC and BLF logs (derail_vector_log) against Debian python3-can's readers and writers,
# and `derail replay` of the same log in the three formats: label "files".
add_executable(vector_log_tool vector_log_tool.cpp)
target_link_libraries(vector_log_tool PRIVATE derail_vector_log derail_files)
add_test(NAME vector_log.oracle_python_can
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/vector_log_oracle.py
          --tool $<TARGET_FILE:vector_log_tool> --derail $<TARGET_FILE:derail>
          --golden ${CMAKE_SOURCE_DIR}/tests/golden/replay --work ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(vector_log.oracle_python_can PROPERTIES LABELS "files;candump" TIMEOUT 300)
find_package(ZLIB REQUIRED)
derail_add_gtest(vector_log_test SOURCES asc_parser_test.cpp blf_reader_test.cpp
                 LIBS derail_vector_log ZLIB::ZLIB LABELS "files;candump")
