# derail_track: the track as an input to the vehicle (host side): rail irregularities generated from
# the German high-speed spectra or read from a CSV of measured geometry, sampled per tick into the
# model's TrackInput. Used by the curving-map builder, the analysis tools and the HIL harness; not
# part of the monitor.
add_library(derail_track STATIC src/track_irregularity.cpp src/irregularity_csv.cpp)
target_include_directories(derail_track PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_track PUBLIC derail_model PRIVATE derail_csv)
target_compile_features(derail_track PUBLIC cxx_std_20)
