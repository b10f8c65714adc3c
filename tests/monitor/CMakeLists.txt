# Monitor tests: every *_test.cpp here is one test binary (label monitor). Files ending in
# _no_heap_test.cpp replace malloc and are built only without sanitizers.
file(GLOB MONITOR_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${MONITOR_TESTS})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "_no_heap_test$")
    if(NOT DERAIL_SANITIZE)
      derail_add_gtest(monitor_${name} SOURCES ${src} ${CMAKE_SOURCE_DIR}/tests/support/alloc_guard.cpp
                       LIBS derail_linux_port derail_map_builder LABELS monitor)
    endif()
  else()
    derail_add_gtest(monitor_${name} SOURCES ${src} LIBS derail_linux_port derail_map_builder LABELS monitor)
    target_compile_definitions(monitor_${name} PRIVATE DERAIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
endforeach()

# The model fault's test forces resets through the tick's test hook (firmware/monitor: the object
# library derail_monitor_test_hooks, linked in front of the product's core).
target_link_libraries(monitor_model_fault_test PRIVATE derail_monitor_test_hooks)

# The generator of the replay golden inputs (run by hand; its logs are committed).
add_executable(make_replay_inputs make_replay_inputs.cpp)
target_link_libraries(make_replay_inputs PRIVATE derail_can derail_candump)
# Hours of recorded inputs, streamed (scripts/long-replay.sh, the test below).
add_executable(make_long_log make_long_log.cpp)
target_link_libraries(make_long_log PRIVATE derail_can derail_candump)

# Half an hour of driving replays in bounded memory: peak resident memory of `derail replay --out`
# at most 32 MB (GNU time's maximum resident set size). Not under the sanitizers (their shadow).
if(NOT DERAIL_SANITIZE)
  add_test(NAME replay_half_hour_in_bounded_memory
           COMMAND ${CMAKE_SOURCE_DIR}/scripts/long-replay.sh 0.5 --derail $<TARGET_FILE:derail>
                   --make-log $<TARGET_FILE:make_long_log> --max-rss-mb 32 --work ${CMAKE_CURRENT_BINARY_DIR}/long_replay)
  set_tests_properties(replay_half_hour_in_bounded_memory PROPERTIES LABELS monitor TIMEOUT 600)
endif()

# Golden "change indication" files: `derail replay` of each committed input log must reproduce the
# committed output log and timeline byte for byte. Regenerate (in a commit that says why) with
#   DERAIL_UPDATE_GOLDEN=1 ctest -R replay_golden
set(GOLDEN_SCENARIOS straight_cruise_300 curve_within_limits_250 overspeed_into_curve_300 safe_speed_into_curve_german_low
    quality_switch_curve_180)
foreach(scenario ${GOLDEN_SCENARIOS})
  add_test(NAME replay_golden_${scenario}
           COMMAND ${CMAKE_COMMAND} -DDERAIL=$<TARGET_FILE:derail> -DSCENARIO=${scenario}
                   -DGOLDEN=${CMAKE_SOURCE_DIR}/tests/golden/replay -DWORK=${CMAKE_CURRENT_BINARY_DIR}/replay
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_golden.cmake)
  set_tests_properties(replay_golden_${scenario} PROPERTIES LABELS "monitor;golden")
endforeach()
# The curve at the safe speed the monitor recommended in the overspeed run (DA_SafeSpeedKmh for the default track
# quality class, german-low: the speed in make_replay_inputs.cpp follows the built-in map): replayed, it must never
# leave normal.
if(TEST replay_golden_safe_speed_into_curve_german_low)
  set_tests_properties(replay_golden_safe_speed_into_curve_german_low PROPERTIES ENVIRONMENT DERAIL_MAX_LEVEL=normal)
endif()

# A track quality class switched on the bus mid-curve (german-low -> german-high, the geometry
# unchanged): the replay's timeline shows the class column and the advisory change at that tick,
# the output TrackQualityInForce and DA_SafeSpeedKmh with it.
add_test(NAME replay_quality_switch_curve
         COMMAND ${CMAKE_COMMAND} -DDERAIL=$<TARGET_FILE:derail> -DPYTHON=/usr/bin/python3
                 -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_quality_switch.py
                 -DINPUT=${CMAKE_SOURCE_DIR}/tests/golden/replay/quality_switch_curve_180.in.log
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/quality_switch -P ${CMAKE_CURRENT_SOURCE_DIR}/replay_quality_switch.cmake)
set_tests_properties(replay_quality_switch_curve PROPERTIES LABELS monitor)

# Live on vcan (natively or in user-mode Linux). Not in sanitizer builds: ASan cannot run inside
# user-mode Linux (its 39-bit address space has no room for the shadow memory; hil/uml/README.md).
if(NOT DERAIL_SANITIZE)
  add_test(NAME monitor_live_vcan
           COMMAND ${CMAKE_SOURCE_DIR}/hil/vcan-run --timeout 240 --
                   ${CMAKE_CURRENT_SOURCE_DIR}/live_vcan_test.sh $<TARGET_FILE:derail>
                   ${CMAKE_SOURCE_DIR}/tests/golden/replay/overspeed_into_curve_300.in.log ${CMAKE_SOURCE_DIR}/io/derail.dbc
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_live_output.py ${CMAKE_CURRENT_BINARY_DIR}/live)
  set_tests_properties(monitor_live_vcan PROPERTIES LABELS "monitor;vcan" TIMEOUT 300)
  add_test(NAME monitor_live_faults_vcan
           COMMAND ${CMAKE_SOURCE_DIR}/hil/vcan-run --timeout 240 --
                   ${CMAKE_CURRENT_SOURCE_DIR}/live_faults_vcan_test.sh $<TARGET_FILE:derail>
                   ${CMAKE_SOURCE_DIR}/tests/golden/replay/straight_cruise_300.in.log ${CMAKE_SOURCE_DIR}/io/derail.dbc
                   ${CMAKE_CURRENT_SOURCE_DIR}/check_live_output.py ${CMAKE_CURRENT_BINARY_DIR}/live_faults)
  set_tests_properties(monitor_live_faults_vcan PROPERTIES LABELS "monitor;vcan" TIMEOUT 300)
endif()

# The DDS bridge of `derail monitor --dds` (DDS publisher gone -> inputs lost). The
# discovered gtest cases get the labels dds;monitor through a ctest include file that runs after
# the discovery's own (TEST_INCLUDE_FILES are read in order).
target_link_libraries(monitor_dds_input_lost_test PRIVATE derail_linux_port)
if(TARGET monitor_dds_bridge_no_heap_test)
  target_link_libraries(monitor_dds_bridge_no_heap_test PRIVATE derail_linux_port)
endif()
set(dds_cases DdsMonitor.PublisherDeletedIsInputsLost DdsMonitor.PublisherSilentIsInputsLostAfterTheDeadline
    DdsMonitor.ATrackQualityClassOverDdsIsTheClassInForceOnTheStatus)
if(NOT DERAIL_SANITIZE)
  list(APPEND dds_cases DdsBridgeNoHeap.RingSideAllocatesNothing
       DdsBridgeNoHeap.APairedChannelsLoopWithItsRecordsOnDdsAllocatesNothing)
endif()
list(JOIN dds_cases " " dds_cases)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/dds_labels.cmake
     "set_tests_properties(${dds_cases} PROPERTIES LABELS \"dds;monitor\" TIMEOUT 60)\n")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/dds_labels.cmake)

# `derail monitor` with [interfaces] dds_security = "required": refuses an unsecured domain, starts
# secured with --dds-config (the test PKI of tests/dds, fixture dds_security_pki), says which.
add_test(NAME monitor_dds_security_required
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/dds_security_required_test.sh $<TARGET_FILE:derail>
                 $<TARGET_FILE:derail-dds-config> ${CMAKE_BINARY_DIR}/tests/dds/security_pki
                 ${CMAKE_CURRENT_BINARY_DIR}/dds_security_required)
set_tests_properties(monitor_dds_security_required PROPERTIES LABELS "monitor;dds;security" TIMEOUT 120
                     FIXTURES_REQUIRED dds_security_pki)
