# derail_vehicle_data: the host's vehicle data, beside the model (may use model and io): vehicle
# parameter sets read from and written to TOML, and the choice of a set by name (default,
# manchester, FILE.toml) with the paper's soft/hard variants, the creep law and the contact model;
# the contact table of a vehicle with profile contact (built in, or a table file this part reads,
# keeps for the process and hands to whoever builds the vehicle).
add_library(derail_vehicle_data STATIC src/vehicle_params_toml.cpp src/vehicle_choice.cpp src/contact_table_file.cpp)
target_include_directories(derail_vehicle_data PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_vehicle_data PUBLIC derail_model derail_toml PRIVATE derail_files fmt::fmt)
