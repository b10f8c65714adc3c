# The model against published references (docs/validation.md): each case's reference values are a
# data file in data/ (with its source); validation_cases.cpp runs the model's own code on the same
# set-up; the tests (label validation) and the report generator call the same functions.
add_library(derail_validation_cases STATIC validation_cases.cpp report.cpp)
target_include_directories(derail_validation_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_SOURCE_DIR}/tests)
target_link_libraries(derail_validation_cases PUBLIC derail_profile_contact derail_model derail_tools derail_files fmt::fmt)

add_executable(derail-validation-report report_main.cpp)
target_link_libraries(derail-validation-report PRIVATE derail_validation_cases derail_files fmt::fmt)
set_target_properties(derail-validation-report PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

derail_add_gtest(validation_test SOURCES validation_test.cpp LIBS derail_validation_cases LABELS validation
                 PROPERTIES ENVIRONMENT "DERAIL_VALIDATION_DATA=${CMAKE_CURRENT_SOURCE_DIR}/data")

# The committed report is what the model gives now (figures aside: gnuplot's output is not compared).
add_test(NAME validation_report_is_current
         COMMAND ${CMAKE_COMMAND} -DREPORT_TOOL=$<TARGET_FILE:derail-validation-report>
                 -DDATA=${CMAKE_CURRENT_SOURCE_DIR}/data -DCOMMITTED=${CMAKE_SOURCE_DIR}/docs/validation.md
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/report_check -P ${CMAKE_CURRENT_SOURCE_DIR}/report_current.cmake)
set_tests_properties(validation_report_is_current PROPERTIES LABELS validation)

# `derail profile contact`: CSV to standard output alone, a file written whole, bad options exit 2
# naming the option.
add_test(NAME profile_contact_command
         COMMAND ${CMAKE_COMMAND} -DDERAIL=$<TARGET_FILE:derail> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/contact_command
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/profile_contact_command.cmake)
set_tests_properties(profile_contact_command PROPERTIES LABELS "validation;tools")
