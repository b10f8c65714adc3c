# tools/profiles: wheel and rail profiles (S1002, 60E1, measured CSV), the rigid wheel-rail
# contact search, the model's contact-geometry table built from it, and EN 15302 equivalent
# conicity. Host only; the table type itself is freestanding, in derail_contact_geometry
# (model/: contact_table.hpp), below the model, so that derail-builtin-contact can build the
# built-in vehicles' tables into it.
add_library(derail_profiles STATIC
  src/profile_curve.cpp
  src/s1002_wheel.cpp
  src/rail_60e1.cpp
  src/spline_profile.cpp
  src/profile_csv.cpp
  src/track_placement.cpp
  src/contact_search.cpp
  src/contact_table_builder.cpp
  src/equivalent_conicity.cpp
  src/profile_choice.cpp
  src/profile_commands.cpp
  src/builtin_contact_source.cpp
)
target_include_directories(derail_profiles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_profiles PUBLIC derail_contact_geometry PRIVATE derail_csv derail_files fmt::fmt)

# `derail profile contact`: the model's own profile contact on a table built here, so it links
# the model (derail_profiles itself does not: the model contains its output).
if(DERAIL_OFFLINE_TOOLS)
  add_library(derail_profile_contact STATIC src/profile_contact_command.cpp)
  target_link_libraries(derail_profile_contact PUBLIC derail_profiles derail_model PRIVATE derail_files fmt::fmt)
endif()

# The option parsing of `derail profile table|conicity|contact` (cli/profile_cli.cpp registers it).
if(DERAIL_OFFLINE_TOOLS)
  add_library(derail_profile_cli STATIC src/profile_cli.cpp)
  target_link_libraries(derail_profile_cli PUBLIC derail_profiles derail_profile_contact PRIVATE derail_cli_checks CLI11::CLI11)
endif()

# The build's generator of the built-in contact geometries (model/builtin).
add_executable(derail-builtin-contact src/builtin_contact_main.cpp)
target_link_libraries(derail-builtin-contact PRIVATE derail_profiles derail_files)
