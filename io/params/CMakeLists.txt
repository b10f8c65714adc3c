file(GLOB SRC CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(derail_params_io STATIC ${SRC})
target_include_directories(derail_params_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_params_io PUBLIC derail_model tomlplusplus::tomlplusplus PRIVATE fmt::fmt)
