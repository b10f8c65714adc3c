# Two channels compared every tick (label channels): every *_test.cpp here is one test binary.
file(GLOB CHANNEL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${CHANNEL_TESTS})
  get_filename_component(name ${src} NAME_WE)
  derail_add_gtest(channels_${name} SOURCES ${src} LIBS derail_monitor_core derail_linux_port LABELS channels)
endforeach()
