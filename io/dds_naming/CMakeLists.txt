# derail_dds_naming: which names the DDS topics and types travel under (native or ROS 2), as words.
# Apart from io/dds so that the monitor's configuration reads it in every build, the cross builds
# without Cyclone DDS included.
add_library(derail_dds_naming STATIC src/naming.cpp)
target_include_directories(derail_dds_naming PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(derail_dds_naming PUBLIC cxx_std_20)
