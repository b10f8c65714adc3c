# The scripts of the README: what scripts/demo.sh and scripts/test.sh install.
add_test(NAME scripts_install_sets COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_sets_test.sh)
set_tests_properties(scripts_install_sets PROPERTIES LABELS unit)

# Every repository path named in docs/ and the READMEs exists.
add_test(NAME scripts_doc_paths
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths_test.py ${PROJECT_SOURCE_DIR})
set_tests_properties(scripts_doc_paths PROPERTIES LABELS unit)

# Every C and C++ file is as clang-format 14 lays it out with the committed .clang-format.
add_test(NAME scripts_check_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format.sh)
set_tests_properties(scripts_check_format PROPERTIES LABELS unit)
