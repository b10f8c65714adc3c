include(GoogleTest)

# One precompiled header for every test executable: GoogleTest and Eigen are parsed once, not in
# each of the ~150 test files (most of the build's time). Its flags are the tests' own.
option(DERAIL_PCH "Precompile the headers every test and command-line file includes" ON)
if(DERAIL_PCH)
  add_library(derail_test_pch OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/support/pch_anchor.cpp)
  target_link_libraries(derail_test_pch PRIVATE GTest::gtest Eigen3::Eigen)
  target_precompile_headers(derail_test_pch PRIVATE <gtest/gtest.h> <Eigen/Core> <array> <cmath> <cstdint>
                                                    <string> <vector>)
endif()

# derail_add_gtest(NAME SOURCES a.cpp ... LIBS lib ... [LABELS l ...] [TEST_PREFIX p.] [PROPERTIES k v ...])
# TEST_PREFIX goes in front of every discovered test's name (e.g. "dds_security."), so that
# `ctest -R` finds a family; PROPERTIES are extra ctest properties of every discovered test.
function(derail_add_gtest name)
  cmake_parse_arguments(T "" "TEST_PREFIX" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest GTest::gtest_main)
  if(DERAIL_PCH)
    target_link_libraries(${name} PRIVATE Eigen3::Eigen)
    target_precompile_headers(${name} REUSE_FROM derail_test_pch)
  endif()
  target_include_directories(${name} PRIVATE ${CMAKE_SOURCE_DIR}/tests)
  set(first_label "")
  if(T_LABELS)
    list(GET T_LABELS 0 first_label)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 TEST_PREFIX "${T_TEST_PREFIX}"
                       PROPERTIES LABELS "${first_label}" ${T_PROPERTIES})
  list(LENGTH T_LABELS label_count)
  if(label_count GREATER 1)
    # CMake 3.25's discovery script splits a list-valued property: several labels are set by a
    # ctest include file that runs after the discovery's own, over the discovered names.
    set(labels_file ${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake)
    file(WRITE ${labels_file} "foreach(t IN LISTS ${name}_TESTS)\n"
                              "  set_tests_properties(\"\${t}\" PROPERTIES LABELS \"${T_LABELS}\")\n"
                              "endforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${labels_file})
  endif()
endfunction()

# Without the offline tools (the sanitizer preset) the tests are the product's: the model, io,
# firmware and the derail executable. The tests of the offline tools (analysis commands, wheel and
# rail profiles, track irregularities) and of the HIL harness then run in the release build only:
# none of their code runs on the train.
set(parts model vehicle_data tools can ring socketcan dds candump vector_log track files security fuzz monitor channels firmware hil
          soak profiles m7 scripts validation)
if(NOT DERAIL_OFFLINE_TOOLS)
  list(REMOVE_ITEM parts tools hil profiles track validation)
elseif(DERAIL_SANITIZE)
  list(REMOVE_ITEM parts hil)
endif()
foreach(part ${parts})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
if(DERAIL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
