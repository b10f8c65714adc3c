# fmt, CLI11 and toml++ from their headers alone, as targets with the same names as their packages'
# (fmt::fmt, CLI11::CLI11, tomlplusplus::tomlplusplus), for cross builds (DERAIL_REPLAY_ONLY).
# The headers are the host's Debian packages (libfmt-dev, libcli11-dev, libtomlplusplus-dev): the
# very versions of the native build, so formatting and parsing are the same code on every target,
# with nothing to install per architecture (no dpkg --add-architecture, no arm64 mirror in CI).
# Only these three directories are exposed, never the host's /usr/include itself, which holds
# x86-64 glibc headers that must not shadow the cross sysroot's.
set(DERAIL_HOST_INCLUDE_DIR /usr/include CACHE PATH "Where the host's fmt/, CLI/ and toml++/ headers are")
set(staged ${CMAKE_BINARY_DIR}/host-header-only)
foreach(dir fmt CLI toml++)
  if(NOT EXISTS ${DERAIL_HOST_INCLUDE_DIR}/${dir})
    message(FATAL_ERROR "header-only dependencies: ${DERAIL_HOST_INCLUDE_DIR}/${dir} not found "
                        "(install libfmt-dev libcli11-dev libtomlplusplus-dev: scripts/install-deps.sh)")
  endif()
  file(MAKE_DIRECTORY ${staged})
  file(CREATE_LINK ${DERAIL_HOST_INCLUDE_DIR}/${dir} ${staged}/${dir} SYMBOLIC)
endforeach()

add_library(fmt::fmt INTERFACE IMPORTED)
set_target_properties(fmt::fmt PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${staged}
                                          INTERFACE_COMPILE_DEFINITIONS FMT_HEADER_ONLY=1)
add_library(CLI11::CLI11 INTERFACE IMPORTED)
set_target_properties(CLI11::CLI11 PROPERTIES INTERFACE_INCLUDE_DIRECTORIES ${staged})
# toml++: the implementation compiled once (TOML_IMPLEMENTATION), the other files see declarations
# only, as with Debian's compiled libtomlplusplus; header-only in every file costs minutes here.
file(WRITE ${staged}/toml_implementation.cpp "#define TOML_IMPLEMENTATION\n#include <toml++/toml.h>\n")
add_library(derail_tomlplusplus STATIC ${staged}/toml_implementation.cpp)
target_include_directories(derail_tomlplusplus SYSTEM PUBLIC ${staged})
target_compile_definitions(derail_tomlplusplus PUBLIC TOML_HEADER_ONLY=0)
add_library(tomlplusplus::tomlplusplus ALIAS derail_tomlplusplus)
