# derail_monitor_core: everything a tick does (inputs, track follower, model step, Y/Q processing,
# alerts, prediction from a curving map built ahead of time, output frames) and the map's format
# and identity. Freestanding: -fno-exceptions -fno-rtti, no heap, no OS call, no libm function
# outside the model's deterministic math (checked on its undefined symbols: tests/firmware).
# derail_monitor_vocabulary: the core's words (alert level and reason, criterion, safe-speed source,
# start-up fault, status flags) and their names. The core speaks them; the transports (io/can, the
# DDS port) carry them. Freestanding, and it includes nothing else.
file(GLOB DERAIL_VOCABULARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/vocabulary/*.cpp)
add_library(derail_monitor_vocabulary STATIC ${DERAIL_VOCABULARY_SOURCES})
target_include_directories(derail_monitor_vocabulary PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(derail_monitor_vocabulary PUBLIC cxx_std_20)
target_compile_options(derail_monitor_vocabulary PRIVATE -fno-exceptions -fno-rtti)

file(GLOB DERAIL_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(derail_monitor_core STATIC ${DERAIL_CORE_SOURCES})
target_include_directories(derail_monitor_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_monitor_core PUBLIC derail_monitor_vocabulary derail_model derail_can)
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
# law, the standard grid, the track follower's default transition, the German track quality
# classes) as constant data. Building it runs the model over irregular track for every cell and
# class (minutes on two cores), so it is generated once into the committed data file
# builtin/default.map (scripts/regenerate-builtin-map.sh); the build copies it to
# <build>/firmware/monitor/builtin/default.map, where cross and sanitizer builds may take it from
# (-DDERAIL_BUILTIN_MAP_FILE=FILE). A test fails when the committed map no longer matches the
# model, the vehicle or the builder's classes (builtin_map_current_test), naming the script.
set(DERAIL_BUILTIN_MAP_FILE "" CACHE FILEPATH "A map file for the built-in map instead of the committed one")
set(builtin_dir ${CMAKE_CURRENT_BINARY_DIR}/builtin)
set(builtin_cpp ${builtin_dir}/builtin_curving_map.cpp)
if(DERAIL_BUILTIN_MAP_FILE)
  set(builtin_map ${DERAIL_BUILTIN_MAP_FILE})
else()
  set(builtin_map ${builtin_dir}/default.map)
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/builtin/default.map ${builtin_map} COPYONLY)
endif()
set(builtin_map_depends ${builtin_map})
add_custom_command(OUTPUT ${builtin_cpp}
                   COMMAND ${CMAKE_COMMAND} -DINPUT=${builtin_map} -DOUTPUT=${builtin_cpp}
                           -DHEADER=derail/monitor/builtin_curving_map.hpp -DNAMESPACE=derail::monitor::builtin
                           -DSYMBOL=kCurvingMap -P ${CMAKE_SOURCE_DIR}/cmake/embed_bytes.cmake
                   DEPENDS ${builtin_map_depends} ${CMAKE_SOURCE_DIR}/cmake/embed_bytes.cmake
                   COMMENT "Embedding the built-in curving map")
add_library(derail_builtin_map STATIC ${builtin_cpp})
target_include_directories(derail_builtin_map PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/builtin/include)
