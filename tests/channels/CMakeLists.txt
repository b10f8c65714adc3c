# Two channels compared every tick (label channels): every *_test.cpp here is one test binary.
file(GLOB CHANNEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
list(FILTER CHANNEL_TESTS EXCLUDE REGEX "/dds_pair_test\\.cpp$")
foreach(src ${CHANNEL_TESTS})
  get_filename_component(name ${src} NAME_WE)
  derail_add_gtest(channels_${name} SOURCES ${src} LIBS derail_monitor_core derail_linux_port LABELS channels)
endforeach()

# A pair over DDS (labels channels;dds): two bridges and two loops on a loopback domain.
if(TARGET derail_dds)
  derail_add_gtest(channels_dds_pair_test SOURCES dds_pair_test.cpp LIBS derail_monitor_core derail_linux_port
                   LABELS channels dds PROPERTIES TIMEOUT 60)
endif()
