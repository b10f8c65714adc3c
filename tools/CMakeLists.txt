# derail_map_builder: the builder of the monitor's curving map and `derail map build`. A host
# program (threads, files, the heap), in every build: the build runs it for the built-in map, and
# every `derail` has `derail map build`.
find_package(Threads REQUIRED)
# derail_progress: the progress line of the long commands (progress.hpp), in every build: `derail
# map build` and derail-hil use it besides the offline tools.
add_library(derail_progress STATIC src/progress.cpp)
target_include_directories(derail_progress PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_progress PRIVATE fmt::fmt)
add_library(derail_map_builder STATIC src/curving_map_builder.cpp src/map_build_command.cpp)
target_include_directories(derail_map_builder PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_map_builder PUBLIC derail_model derail_track derail_vehicle_data derail_monitor_core Threads::Threads
                                         PRIVATE derail_monitor_config derail_files derail_progress fmt::fmt)

# derail_tools: the offline commands (simulate, sweeps, the paper's figures, critical speeds, the
# report, gnuplot). Host programs: threads, files, the heap. Kept out of the product: firmware/
# never includes them, and a build with DERAIL_OFFLINE_TOOLS=OFF (cross and sanitizer builds) has
# none of them.
if(DERAIL_OFFLINE_TOOLS)
  file(GLOB DERAIL_TOOLS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
  list(REMOVE_ITEM DERAIL_TOOLS_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/curving_map_builder.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/src/map_build_command.cpp
                                        ${CMAKE_CURRENT_SOURCE_DIR}/src/progress.cpp)
  add_library(derail_tools STATIC ${DERAIL_TOOLS_SOURCES})
  target_include_directories(derail_tools PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_link_libraries(derail_tools PUBLIC derail_model derail_track derail_vehicle_data derail_monitor_core derail_files
                                            derail_candump derail_progress Threads::Threads
                                     PRIVATE derail_monitor_config fmt::fmt)
endif()
add_subdirectory(profiles)  # wheel and rail profiles, contact-geometry tables, conicity
