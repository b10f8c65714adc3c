# io/: wire formats and transports only (no model header is included here): the CAN frame set and
# its codec, candump logs, Vector ASC/BLF logs, SocketCAN, Cyclone DDS, clocks, the lock-free ring,
# TOML, files written whole, numeric text tables. dds_naming is the one part of DDS every build has.
foreach(part clocks ring can socketcan dds_naming dds candump vector_log toml_reader files csv)
  if(DERAIL_REPLAY_ONLY AND part MATCHES "^(socketcan|dds)$")
    continue()  # `derail replay` needs neither; Cyclone DDS has no arm64 build in the cross sysroot
  endif()
  add_subdirectory(${part})
endforeach()
