# derail_monitor_core: everything a tick does (inputs, track follower, model step, Y/Q processing,
# alerts, prediction from a curving map built ahead of time, output frames) and the map's format
# and identity. Freestanding: -fno-exceptions -fno-rtti, no heap, no OS call, no libm function
# outside the model's deterministic math (checked on its undefined symbols: tests/firmware).
file(GLOB DERAIL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(derail_monitor_core STATIC ${DERAIL_CORE_SOURCES})
target_include_directories(derail_monitor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_monitor_core PUBLIC derail_model derail_can)
target_compile_options(derail_monitor_core PRIVATE -fno-exceptions -fno-rtti)

# Test builds only: the tick (monitor.cpp) compiled with its test hook, DERAIL_MONITOR_TEST_HOOKS
# (a forced model reset: tests/monitor/monitor_test_access.hpp). An object library: a test links it
# with derail_monitor_core, and its objects, linked first, stand in for the archive's monitor.cpp.
# The product (derail_monitor_core, every image) is compiled without the hook. Not built by default.
add_library(derail_monitor_test_hooks OBJECT EXCLUDE_FROM_ALL src/monitor.cpp)
target_link_libraries(derail_monitor_test_hooks PUBLIC derail_monitor_core)
target_compile_definitions(derail_monitor_test_hooks PRIVATE DERAIL_MONITOR_TEST_HOOKS=1)
target_compile_options(derail_monitor_test_hooks PRIVATE -fno-exceptions -fno-rtti)
# Test images only (firmware/m7: derail-m7-model-reset, tests/m7/model_fault_test.sh): the same,
# with a fixed schedule of forced resets, at ticks 400 and 1200 (2 s and 6 s into a run: a single
# reset that clears, then one 4 s after it, within the 10 s latch). The image cannot be told at
# run time; this is how it is told at build time.
add_library(derail_monitor_test_reset_schedule OBJECT EXCLUDE_FROM_ALL src/monitor.cpp)
target_link_libraries(derail_monitor_test_reset_schedule PUBLIC derail_monitor_core)
target_compile_definitions(derail_monitor_test_reset_schedule PRIVATE DERAIL_MONITOR_TEST_HOOKS=1
                           "DERAIL_MONITOR_TEST_RESET_TICKS=400,1200")
target_compile_options(derail_monitor_test_reset_schedule PRIVATE -fno-exceptions -fno-rtti)

# derail_builtin_map: the built-in vehicle's curving map (the default vehicle, its default creep
# law, the standard grid, the track follower's default transition) as constant data, generated at
# build time by derail-map-build. A cross or sanitizer build may take the map file of a native
# build instead (-DDERAIL_BUILTIN_MAP_FILE=FILE): the same bytes, checked at start-up like any map.
set(DERAIL_BUILTIN_MAP_FILE "" CACHE FILEPATH "A prebuilt map file for the built-in map (cross and sanitizer builds)")
set(builtin_dir ${CMAKE_CURRENT_BINARY_DIR}/builtin)
set(builtin_cpp ${builtin_dir}/builtin_curving_map.cpp)
if(DERAIL_BUILTIN_MAP_FILE)
  set(builtin_map ${DERAIL_BUILTIN_MAP_FILE})
  set(builtin_map_depends ${DERAIL_BUILTIN_MAP_FILE})
elseif(DERAIL_BARE_METAL)
  return()  # no generator here: the bare-metal build has no built-in map without a map file
else()
  if(CMAKE_CROSSCOMPILING)
    message(FATAL_ERROR "a cross build needs -DDERAIL_BUILTIN_MAP_FILE=FILE (a native build's firmware/core/builtin/default.map)")
  endif()
  set(builtin_map ${builtin_dir}/default.map)
  add_custom_command(OUTPUT ${builtin_map}
                     COMMAND ${CMAKE_COMMAND} -E make_directory ${builtin_dir}
                     COMMAND derail-map-build --vehicle default --out ${builtin_map} --quiet
                     DEPENDS derail-map-build
                     COMMENT "Building the built-in vehicle's curving map (runs the model: seconds)")
  set(builtin_map_depends ${builtin_map} derail-map-build)
endif()
add_custom_command(OUTPUT ${builtin_cpp}
                   COMMAND ${CMAKE_COMMAND} -DINPUT=${builtin_map} -DOUTPUT=${builtin_cpp}
                           -DHEADER=derail/monitor/builtin_curving_map.hpp -DNAMESPACE=derail::monitor::builtin
                           -DSYMBOL=kCurvingMap -P ${CMAKE_SOURCE_DIR}/cmake/embed_bytes.cmake
                   DEPENDS ${builtin_map_depends} ${CMAKE_SOURCE_DIR}/cmake/embed_bytes.cmake
                   COMMENT "Embedding the built-in curving map")
add_library(derail_builtin_map STATIC ${builtin_cpp})
target_include_directories(derail_builtin_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/builtin/include)
