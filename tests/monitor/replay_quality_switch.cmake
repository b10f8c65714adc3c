# The replay test of a class switch on the bus (see CMakeLists.txt): `derail replay` of the
# committed log, then check_quality_switch.py on its timeline and output.
# -DDERAIL -DPYTHON -DCHECK -DINPUT -DWORK
file(MAKE_DIRECTORY ${WORK})
set(out ${WORK}/quality_switch.out.log)
set(timeline ${WORK}/quality_switch.timeline.txt)
execute_process(COMMAND ${DERAIL} replay ${INPUT} --out ${out} RESULT_VARIABLE rc OUTPUT_FILE ${timeline} ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "derail replay ${INPUT} failed (${rc}): ${err}")
endif()
execute_process(COMMAND ${PYTHON} ${CHECK} ${INPUT} ${timeline} ${out} RESULT_VARIABLE rc OUTPUT_VARIABLE said ERROR_VARIABLE err)
message(STATUS "${said}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${err}")
endif()
