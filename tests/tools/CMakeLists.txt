derail_add_gtest(simulate_command_test SOURCES simulate_command_test.cpp LIBS derail_tools LABELS tools)

# The real executable, end to end: byte-identical CSV run after run, summary, and bad arguments.
add_test(NAME derail_simulate_cli
         COMMAND ${CMAKE_COMMAND} -DDERAIL=$<TARGET_FILE:derail> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/simulate_cli
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/simulate_cli.cmake)
set_tests_properties(derail_simulate_cli PROPERTIES LABELS tools)

derail_add_gtest(analysis_test SOURCES analysis_test.cpp LIBS derail_tools LABELS tools)

# The progress line of the long commands: its text, its update rate, threads (progress.hpp); on
# a terminal and off it, end to end (progress_tty_test.py: stderr to a file, --quiet, a pty).
derail_add_gtest(progress_test SOURCES progress_test.cpp LIBS derail_progress LABELS tools)
if(TARGET derail-hil)
  add_test(NAME derail_progress_tty
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/progress_tty_test.py $<TARGET_FILE:derail>
                   $<TARGET_FILE:derail-hil> ${CMAKE_SOURCE_DIR}/hil/scenarios/curve_6000_150.toml
                   ${CMAKE_CURRENT_BINARY_DIR}/progress_tty)
  set_tests_properties(derail_progress_tty PROPERTIES LABELS tools TIMEOUT 300)
endif()

# The picture of a monitor run, drawn from its logs (derail replay --plot, derail-hil run --report).
derail_add_gtest(monitor_run_plot_test SOURCES monitor_run_plot_test.cpp LIBS derail_tools LABELS tools)

# The curving map's builder against direct runs of the model; lookups and safe speed on built maps.
# Label "long": many whole runs of the model (minutes under the sanitizers, which the sanitizer
# test preset leaves out; the release run keeps them, and the model's code is covered under the
# sanitizers by the shorter tests).
derail_add_gtest(curving_map_builder_test SOURCES curving_map_builder_test.cpp LIBS derail_map_builder LABELS tools monitor long)

# The builder's track quality classes: statistic, flat track against steady, picks, determinism.
derail_add_gtest(quality_class_builder_test SOURCES quality_class_builder_test.cpp LIBS derail_map_builder
                 LABELS tools monitor long)

# The safe speed for a class of irregular track against `derail simulate` on that class, over seeds
# the map never saw (30 runs of 40 s: seconds in a release build).
derail_add_gtest(irregular_track_safe_speed_test SOURCES irregular_track_safe_speed_test.cpp
                 LIBS derail_tools derail_builtin_map LABELS tools monitor)

# The command-line convention of every subcommand that writes files or CSV (README). Not in
# sanitizer builds: the convention does not depend on the build, and its dozens of whole runs take
# minutes there (derail_simulate_cli runs the same code under the sanitizers).
if(TARGET derail-hil AND NOT DERAIL_SANITIZE)
  add_test(NAME derail_cli_convention
           COMMAND ${CMAKE_COMMAND} -DDERAIL=$<TARGET_FILE:derail> -DDERAIL_HIL=$<TARGET_FILE:derail-hil>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_convention -DSOURCE=${CMAKE_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_convention.cmake)
  set_tests_properties(derail_cli_convention PROPERTIES LABELS tools TIMEOUT 120)
endif()

# Hostile input on the real executables: every numeric option and scenario key bounded, every CLI
# error status 2 naming the option or key, every write to standard output checked (status 1).
# Not in sanitizer builds, for the reason above (derail-hil is not built there either).
if(TARGET derail-hil AND NOT DERAIL_SANITIZE)
  add_test(NAME derail_cli_bounds
           COMMAND ${CMAKE_COMMAND} -DDERAIL=$<TARGET_FILE:derail> -DDERAIL_HIL=$<TARGET_FILE:derail-hil>
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli_bounds -DSOURCE=${CMAKE_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_bounds.cmake)
  set_tests_properties(derail_cli_bounds PROPERTIES LABELS tools TIMEOUT 300)
endif()
