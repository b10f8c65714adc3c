# Regenerates the validation report into WORK and compares it with the committed one, byte for byte.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/docs)
execute_process(COMMAND ${REPORT_TOOL} ${DATA} ${WORK}/docs/validation.md RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT EXISTS ${WORK}/docs/validation.md)
  message(FATAL_ERROR "the report was not written (${rc}): ${err}")
endif()
file(READ ${WORK}/docs/validation.md fresh)
file(READ ${COMMITTED} committed)
if(NOT fresh STREQUAL committed)
  message(FATAL_ERROR "docs/validation.md is not what the model gives now: regenerate it with scripts/validation-report.sh "
                      "(the fresh one: ${WORK}/docs/validation.md)")
endif()
