# The HIL scenario library (hil/scenarios/*.toml): per scenario an offline run against its golden
# output (hil_offline_NAME) and a live run on a real vcan (hil_live_NAME; natively or in user-mode
# Linux through hil/vcan-run, which derail-hil starts itself). Plus the harness self-test: a monitor
# with broken thresholds must make the overspeed scenario fail, naming the expectation.
if(NOT TARGET derail-hil)
  return()
endif()
file(GLOB DERAIL_HIL_SCENARIOS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/hil/scenarios/*.toml)
foreach(toml ${DERAIL_HIL_SCENARIOS})
  get_filename_component(name ${toml} NAME_WE)
  # Offline, each run also writes its verdict report and the plot of the run beside it.
  add_test(NAME hil_offline_${name}
           COMMAND derail-hil run --offline ${toml} --derail $<TARGET_FILE:derail>
                   --report ${CMAKE_CURRENT_BINARY_DIR}/report/${name})
  set_tests_properties(hil_offline_${name} PROPERTIES LABELS hil TIMEOUT 300)
  # (A [pair] scenario runs as a pair: its missing-record limit as the live pair tests' below.)
  add_test(NAME hil_live_${name} COMMAND derail-hil run ${toml} --derail $<TARGET_FILE:derail> --pair-max-missing-ticks 60)
  set_tests_properties(hil_live_${name} PROPERTIES LABELS "hil;vcan" TIMEOUT 600)
endforeach()

# The whole library with the monitor as a two-channel pair, offline: the checker's record of every
# tick equal to the master's (the CRC storm's included), no disagreement, the master's outputs the
# same with the checker's records heard (pair_records.hpp).
add_test(NAME hil_offline_pair_library
         COMMAND derail-hil run --offline --pair ${DERAIL_HIL_SCENARIOS} --derail $<TARGET_FILE:derail>)
set_tests_properties(hil_offline_pair_library PROPERTIES LABELS "hil;channels" TIMEOUT 300)

# Live pairs of two builds on one vcan: this build's derail (clang) as channel a, the gcc preset's
# (GCC 12; scripts/test.sh builds it) as channel b, the CRC storm among them. The missing-record
# limit is 60 ticks here, not the default 2: user-mode Linux on a shared host stalls a channel for
# tens to hundreds of milliseconds (docs/safety.md).
set(DERAIL_PAIR_DERAIL "${CMAKE_SOURCE_DIR}/build/gcc/bin/derail"
    CACHE FILEPATH "The live pair tests' channel b: another build's derail (the gcc preset's)")
foreach(name crc_storm curve_6000_300 overspeed_curve_1500_300)
  add_test(NAME hil_live_pair_${name}
           COMMAND derail-hil run --pair --pair-derail ${DERAIL_PAIR_DERAIL} --pair-max-missing-ticks 60
                   ${CMAKE_SOURCE_DIR}/hil/scenarios/${name}.toml --derail $<TARGET_FILE:derail>)
  set_tests_properties(hil_live_pair_${name} PROPERTIES LABELS "hil;vcan;channels" TIMEOUT 600)
endforeach()

# The DDS-fed scenario live on a secured domain (feeder = authorised publisher, monitor requires
# security; the test PKI of tests/dds).
set(DERAIL_HIL_DDS_SCENARIO ${CMAKE_SOURCE_DIR}/hil/scenarios/dds_fed_curve.toml)
if(EXISTS ${DERAIL_HIL_DDS_SCENARIO} AND TARGET derail-dds-config)
  add_test(NAME hil_live_dds_fed_curve_secured
           COMMAND ${CMAKE_CURRENT_LIST_DIR}/dds_secured_live_test.sh $<TARGET_FILE:derail-hil> $<TARGET_FILE:derail>
                   $<TARGET_FILE:derail-dds-config> ${CMAKE_BINARY_DIR}/tests/dds/security_pki ${DERAIL_HIL_DDS_SCENARIO}
                   ${CMAKE_CURRENT_BINARY_DIR}/dds_secured_live)
  set_tests_properties(hil_live_dds_fed_curve_secured PROPERTIES LABELS "hil;vcan;dds;security" TIMEOUT 600
                       FIXTURES_REQUIRED dds_security_pki)
endif()

# The DDS-fed scenario live under ROS 2 names: the feeder on rt/derail/track_input, the monitor
# with --dds-naming ros2.
if(EXISTS ${DERAIL_HIL_DDS_SCENARIO})
  add_test(NAME hil_live_dds_fed_curve_ros2_names
           COMMAND derail-hil run ${DERAIL_HIL_DDS_SCENARIO} --dds-naming ros2 --derail $<TARGET_FILE:derail>)
  set_tests_properties(hil_live_dds_fed_curve_ros2_names PROPERTIES LABELS "hil;vcan;dds;formats" TIMEOUT 600)
endif()

set(DERAIL_HIL_OVERSPEED ${CMAKE_SOURCE_DIR}/hil/scenarios/overspeed_curve_1500_300.toml)
if(EXISTS ${DERAIL_HIL_OVERSPEED})
  foreach(mode offline live)
    set(test_name hil_broken_threshold_fails)
    set(flag --offline)
    set(labels hil)
    if(mode STREQUAL live)
      set(test_name hil_live_broken_threshold_fails)
      set(flag "")
      set(labels "hil;vcan")
    endif()
    add_test(NAME ${test_name}
             COMMAND ${CMAKE_COMMAND} -DDERAIL_HIL=$<TARGET_FILE:derail-hil> -DDERAIL=$<TARGET_FILE:derail>
                     -DSCENARIO=${DERAIL_HIL_OVERSPEED} -DCONFIG=${CMAKE_CURRENT_LIST_DIR}/broken_threshold.toml
                     "-DEXPECT_FAIL=safe speed ahead" -DMODE=${flag}
                     -P ${CMAKE_CURRENT_LIST_DIR}/broken_threshold_check.cmake)
    set_tests_properties(${test_name} PROPERTIES LABELS "${labels}" TIMEOUT 600)
  endforeach()
endif()

# --junit read as CI servers read it (junit_consumer_test.py: xml.etree, xmllint against
# junit.xsd): the broken-threshold run offline shows its failed expectation as a <failure>, and
# two passing scenarios (with their golden comparisons) none.
if(EXISTS ${DERAIL_HIL_OVERSPEED})
  add_test(NAME hil_junit_broken_threshold_failures
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/junit_consumer_test.py
                   --xml ${CMAKE_CURRENT_BINARY_DIR}/junit/broken_threshold.xml "--fail=safe speed ahead" --rc 1 --
                   $<TARGET_FILE:derail-hil> run --offline ${DERAIL_HIL_OVERSPEED} --derail $<TARGET_FILE:derail>
                   --monitor-config ${CMAKE_CURRENT_LIST_DIR}/broken_threshold.toml --no-golden
                   --junit ${CMAKE_CURRENT_BINARY_DIR}/junit/broken_threshold.xml)
  add_test(NAME hil_junit_passing_scenarios_no_failures
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_LIST_DIR}/junit_consumer_test.py
                   --xml ${CMAKE_CURRENT_BINARY_DIR}/junit/passing.xml --rc 0 --
                   $<TARGET_FILE:derail-hil> run --offline ${DERAIL_HIL_OVERSPEED}
                   ${CMAKE_SOURCE_DIR}/hil/scenarios/crc_storm.toml --derail $<TARGET_FILE:derail>
                   --junit ${CMAKE_CURRENT_BINARY_DIR}/junit/passing.xml)
  set_tests_properties(hil_junit_broken_threshold_failures hil_junit_passing_scenarios_no_failures
                       PROPERTIES LABELS hil TIMEOUT 300)
endif()
