# Security checks that are not one library's: the systemd unit's hardening score (label security).
add_test(NAME service_hardening_security
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/service_hardening_test.sh ${CMAKE_SOURCE_DIR}/firmware/linux_port/derail-monitor.service 3.5)
set_tests_properties(service_hardening_security PROPERTIES LABELS "firmware;security" TIMEOUT 60)
