# HIL harness tests. Unit tests: every *_test.cpp here is one GoogleTest binary (label hil);
# files ending in _no_heap_test.cpp replace malloc (tests/support/alloc_guard.hpp) and are built
# only without sanitizers.
# The scenario library (hil/scenarios/*.toml) is registered by scenarios.cmake (offline goldens
# and live runs against vcan); bus-level tests of the replayer/recorder by live.cmake.
file(GLOB DERAIL_HIL_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${DERAIL_HIL_TESTS})
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "_no_heap_test$")
    if(DERAIL_SANITIZE)
      continue()
    endif()
    derail_add_gtest(hil_${name} SOURCES ${src} ${CMAKE_SOURCE_DIR}/tests/support/alloc_guard.cpp LIBS derail_hil
                     LABELS hil)
  else()
    derail_add_gtest(hil_${name} SOURCES ${src} LIBS derail_hil LABELS hil)
  endif()
  target_compile_definitions(hil_${name} PRIVATE DERAIL_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
foreach(part scenarios live)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${part}.cmake)
  endif()
endforeach()
