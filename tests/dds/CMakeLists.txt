# DDS tests: loopback only (every domain from loopback_domain_config_xml, with a per-process
# Discovery/Tag), bounded waits. CYCLONEDDS_URI is never needed: domains are created from
# explicit XML, and domain_config_test proves the variable is ignored.
# Sanitizers: with every entity deleted before exit (Domain's destructor), Cyclone 0.10.2 leaves
# nothing for LeakSanitizer and trips neither ASan nor UBSan, so no suppression file is needed
# (checked with ASAN_OPTIONS=detect_leaks=1:abort_on_error=1, UBSAN halt_on_error=1).
if(NOT TARGET derail_dds)
  return()
endif()

set(DDS_TESTS domain_config_test pubsub_test input_lost_test can_conversion_test)
foreach(t ${DDS_TESTS})
  derail_add_gtest(${t} SOURCES ${t}.cpp LIBS derail_dds LABELS dds)
endforeach()

# A publisher in its own process, for the two-process test (real loopback traffic, lease loss).
add_executable(dds_test_publisher dds_test_publisher.cpp)
target_link_libraries(dds_test_publisher PRIVATE derail_dds)
target_include_directories(dds_test_publisher PRIVATE ${CMAKE_SOURCE_DIR}/tests)
derail_add_gtest(two_process_test SOURCES two_process_test.cpp LIBS derail_dds LABELS dds)
# The ROS 2 names: topics, types, conversions, and the monitor run with dds_naming = "ros2".
derail_add_gtest(dds_ros2_names_test SOURCES ros2_names_test.cpp LIBS derail_dds LABELS dds formats
                 PROPERTIES TIMEOUT 60)
target_compile_definitions(dds_ros2_names_test PRIVATE DERAIL="$<TARGET_FILE:derail>")
add_dependencies(dds_ros2_names_test derail)
# The IDL the ROS 2 names are built with is what Debian's rosidl-tools translate the messages to.
add_test(NAME ros2_idl_is_rosidl_translation COMMAND ${PROJECT_SOURCE_DIR}/scripts/ros2-idl.sh --check)
set_tests_properties(ros2_idl_is_rosidl_translation PROPERTIES LABELS "dds;formats")
target_compile_definitions(two_process_test PRIVATE
                           DERAIL_DDS_TEST_PUBLISHER="$<TARGET_FILE:dds_test_publisher>")
add_dependencies(two_process_test dds_test_publisher)

if(NOT DERAIL_SANITIZE)
  # Replaces malloc for the whole binary: incompatible with ASan, so only in plain builds.
  derail_add_gtest(dds_no_heap_test SOURCES dds_no_heap_test.cpp
                   ${CMAKE_SOURCE_DIR}/tests/support/alloc_guard.cpp LIBS derail_dds LABELS dds)
endif()

# DDS Security (labels dds;security; ctest names dds_security.*). The test PKI is generated at
# test time into the build tree by the project's script (fixture dds_security_pki: domains 0 (the monitor's)
# and 100..199 (test_domain_id()), valid 2 days, with the expired identity); no key is committed.
set(DERAIL_DDS_SECURITY_PKI ${CMAKE_CURRENT_BINARY_DIR}/security_pki)
add_test(NAME dds_security_pki
         COMMAND ${CMAKE_SOURCE_DIR}/scripts/make-dds-security.sh ${DERAIL_DDS_SECURITY_PKI}
                 --force --expired --days 2 --domain 0-199)
set_tests_properties(dds_security_pki PROPERTIES LABELS "dds;security" FIXTURES_SETUP dds_security_pki TIMEOUT 60)

# One participant with its own identity in its own process (publisher, read-only client, echo).
add_executable(dds_security_peer dds_security_peer.cpp)
target_link_libraries(dds_security_peer PRIVATE derail_dds)
target_include_directories(dds_security_peer PRIVATE ${CMAKE_SOURCE_DIR}/tests)
if(DERAIL_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # One peer runs under libfaketime (LD_PRELOAD). Clang links the ASan runtime statically, where its
  # start-up calls the preloaded clock_gettime before libfaketime is initialised and the peer hangs;
  # as a shared library (GCC's way) the runtime loads first and both work.
  execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-runtime-dir OUTPUT_VARIABLE clang_runtime_dir
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  target_link_options(dds_security_peer PRIVATE -shared-libasan)
  set_target_properties(dds_security_peer PROPERTIES BUILD_RPATH ${clang_runtime_dir})
endif()

set(DERAIL_LIBFAKETIME /usr/lib/x86_64-linux-gnu/faketime/libfaketimeMT.so.1)
derail_add_gtest(dds_security_test SOURCES security_test.cpp LIBS derail_dds LABELS dds security
                 TEST_PREFIX "dds_security." PROPERTIES FIXTURES_REQUIRED dds_security_pki TIMEOUT 120)
target_compile_definitions(dds_security_test PRIVATE
                           DERAIL_DDS_SECURITY_PKI="${DERAIL_DDS_SECURITY_PKI}"
                           DERAIL_DDS_SECURITY_PEER="$<TARGET_FILE:dds_security_peer>"
                           DERAIL_LIBFAKETIME="${DERAIL_LIBFAKETIME}")
add_dependencies(dds_security_test dds_security_peer)
# On the wire (tcpdump on lo, this test's ports only): needs root for the capture, skipped otherwise.
derail_add_gtest(dds_security_wire_test SOURCES security_wire_test.cpp LIBS derail_dds LABELS dds security
                 TEST_PREFIX "dds_security." PROPERTIES FIXTURES_REQUIRED dds_security_pki TIMEOUT 120)
target_compile_definitions(dds_security_wire_test PRIVATE
                           DERAIL_DDS_SECURITY_PKI="${DERAIL_DDS_SECURITY_PKI}"
                           DERAIL_DDS_SECURITY_PEER="$<TARGET_FILE:dds_security_peer>")
add_dependencies(dds_security_wire_test dds_security_peer)
