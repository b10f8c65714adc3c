# Two channels compared every tick (label channels): every *_test.cpp here is one test binary.
file(GLOB CHANNEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER CHANNEL_TESTS EXCLUDE REGEX "/dds_pair(_processes)?_test\\.cpp$")
foreach(src ${CHANNEL_TESTS})
  get_filename_component(name ${src} NAME_WE)
  derail_add_gtest(channels_${name} SOURCES ${src} LIBS derail_monitor_core derail_linux_port LABELS channels)
endforeach()

# A pair over DDS (labels channels;dds): two bridges and two loops on a loopback domain, and two
# `derail monitor --dds --channel a|b` processes on the monitor's domain with the test's own tag.
if(TARGET derail_dds)
  derail_add_gtest(channels_dds_pair_test SOURCES dds_pair_test.cpp LIBS derail_monitor_core derail_linux_port
                   LABELS channels dds PROPERTIES TIMEOUT 60)
  # Serial: three processes of 200 Hz work on two cores beside other tests stall a channel (seen).
  derail_add_gtest(channels_dds_pair_processes_test SOURCES dds_pair_processes_test.cpp LIBS derail_dds
                   LABELS channels dds PROPERTIES TIMEOUT 60 RUN_SERIAL TRUE)
  target_compile_definitions(channels_dds_pair_processes_test PRIVATE DERAIL="$<TARGET_FILE:derail>")
  add_dependencies(channels_dds_pair_processes_test derail)
endif()
