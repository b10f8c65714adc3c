# derail_vector_log: Vector's CAN logs on a host: ASC read and written (line by line), BLF read
# (container by container, inflated with zlib), and open_log(), which opens a log of any format by
# its extension as the candump text every replay streams. Host only (stdio, zlib).
if(DERAIL_REPLAY_ONLY)
  # The cross sysroots hold no zlib: there a compressed BLF container is refused with the reason.
  find_package(ZLIB)
else()
  find_package(ZLIB REQUIRED)
endif()
add_library(derail_vector_log STATIC
  src/vector_time.cpp src/asc_parser.cpp src/asc_reader.cpp src/asc_writer.cpp src/blf_reader.cpp src/log_input.cpp)
target_include_directories(derail_vector_log PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(derail_vector_log PUBLIC derail_candump PRIVATE derail_files)
if(ZLIB_FOUND)
  target_link_libraries(derail_vector_log PRIVATE ZLIB::ZLIB)
  target_compile_definitions(derail_vector_log PRIVATE DERAIL_HAVE_ZLIB=1)
endif()
