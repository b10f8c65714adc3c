# derail_dds: the DDS interface (io/idl/derail.idl) on Cyclone DDS 0.10 (C API), loopback-only by default.
find_package(CycloneDDS REQUIRED)

# idlc generates C; the project itself is C++ only.
enable_language(C)

# io/idl/derail.idl is the single source of truth for the DDS types.
set(DERAIL_IDL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/../idl/derail.idl)
idlc_generate(TARGET derail_idl FILES ${DERAIL_IDL_FILE})
# The ROS 2 names' types: the IDL rosidl translates io/ros2/derail_msgs/msg to (checked by
# scripts/ros2-idl.sh --check), generated as derail_msgs/msg/Name.h. idlc skips the comments
# rosidl carries as @verbatim annotations, saying so once a file.
file(GLOB DERAIL_ROS2_IDL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/../ros2/idl/derail_msgs/msg/*.idl)
idlc_generate(TARGET derail_ros2_idl FILES ${DERAIL_ROS2_IDL_FILES} BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/../ros2/idl
              DEFAULT_EXTENSIBILITY final)

# The generated C compiled once, in its own library. It builds cleanly under the project's
# global -Werror -Wconversion -Wpedantic with Cyclone 0.10.2, so no warning is relaxed here;
# should a future idlc emit warnings, relax them on THIS target only (target_compile_options),
# never globally. Linking derail_idl PRIVATE keeps its INTERFACE_SOURCES (the .c) from being
# compiled a second time into every consumer.
add_library(derail_dds_types STATIC ${CMAKE_CURRENT_SOURCE_DIR}/src/derail_idl_anchor.c)
target_link_libraries(derail_dds_types PRIVATE derail_idl derail_ros2_idl PUBLIC CycloneDDS::ddsc)
# SYSTEM: the generated header and Cyclone's headers are not ours to lint from C++.
target_include_directories(derail_dds_types SYSTEM PUBLIC ${CMAKE_CURRENT_BINARY_DIR})

file(GLOB DERAIL_DDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(derail_dds STATIC ${DERAIL_DDS_SOURCES})
target_include_directories(derail_dds PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(derail_dds PUBLIC cxx_std_20)
target_link_libraries(derail_dds PUBLIC derail_dds_naming derail_dds_types derail_can derail_ring CycloneDDS::ddsc PRIVATE derail_files)

# derail-dds-config: the secured loopback configuration of one identity, for --dds-config FILE.
add_executable(derail-dds-config ${CMAKE_CURRENT_SOURCE_DIR}/tools/derail_dds_config.cpp)
target_link_libraries(derail-dds-config PRIVATE derail_dds derail_files derail_cli_checks CLI11::CLI11)
