# derail_toml: one TOML reader (parse errors with file:line:col, typed key readers that name the key)
# for every TOML file of the project: vehicle parameters, monitor configuration, HIL scenarios.
add_library(derail_toml STATIC src/toml_reader.cpp)
target_include_directories(derail_toml PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_toml PUBLIC tomlplusplus::tomlplusplus PRIVATE fmt::fmt)
