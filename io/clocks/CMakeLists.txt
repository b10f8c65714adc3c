add_library(derail_clock INTERFACE)
target_include_directories(derail_clock INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
