# derail_can: the CAN frame set codec (DBC-described signals, E2E, typed messages).
# Pure computation: no sockets, no allocation on the encode/decode path.
file(GLOB DERAIL_CAN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(derail_can STATIC ${DERAIL_CAN_SOURCES})
target_include_directories(derail_can PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(derail_can PUBLIC cxx_std_20)
# The messages carry the monitor core's vocabulary (derail/monitor/alert_level.hpp, ...), nothing else of the core.
target_link_libraries(derail_can PUBLIC derail_monitor_vocabulary)
# The interface control document the tables in frame_set.hpp mirror.
set(DERAIL_DBC_FILE ${CMAKE_CURRENT_SOURCE_DIR}/../derail.dbc CACHE INTERNAL "derail DBC file")
target_compile_options(derail_can PRIVATE -fno-exceptions -fno-rtti)  # freestanding: the monitor core links it
