# Hostile input on the real executables (README, "Conventions of the command line"): every numeric
# option and scenario key has a range that keeps time and memory bounded, and a value out of it is
# an error naming the option or key with exit status 2 (CLI11's own conversion and parse errors
# too, which were 104 ... 109); every command that prints to standard output exits 1 when the
# write fails (/dev/full), where it used to exit 0 with nothing written. Each check below failed
# on the head before these rules (an abort, a run for ever, an empty table, status 0 or 104).
# Run by ctest with -DDERAIL=<exe> -DDERAIL_HIL=<exe> -DWORK=<dir> -DSOURCE=<repo>.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

# The command must exit 2 within 60 s (a run that never ends fails here instead of hanging) and
# its standard error must contain `expected_text`.
function(run_status_2 expected_text)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK} TIMEOUT 60 RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc STREQUAL "2")
    message(FATAL_ERROR "${ARGN}: expected exit status 2, got '${rc}': ${err}")
  endif()
  string(FIND "${err}" "${expected_text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${ARGN}: expected '${expected_text}' in the error, got: ${err}")
  endif()
endfunction()

# Standard output is /dev/full: the command must exit 1 and say so.
function(run_stdout_full)
  execute_process(COMMAND ${ARGN} WORKING_DIRECTORY ${WORK} TIMEOUT 120 RESULT_VARIABLE rc OUTPUT_FILE /dev/full ERROR_VARIABLE err)
  if(NOT rc STREQUAL "1")
    message(FATAL_ERROR "${ARGN} > /dev/full: expected exit status 1, got '${rc}': ${err}")
  endif()
  string(FIND "${err}" "cannot write to standard output" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "${ARGN} > /dev/full: expected 'cannot write to standard output', got: ${err}")
  endif()
endfunction()

# CLI11's errors: a value that does not convert, an unknown option, a missing argument: status 2.
run_status_2("--every" ${DERAIL} simulate --speed-kmh 100 --every 99999999999)
run_status_2("--threads" ${DERAIL} sweep --threads 99999999999)
run_status_2("--threads" ${DERAIL} critical-speed --threads 99999999999)
run_status_2("--threads" ${DERAIL} map build --threads 99999999999 --out ${WORK}/m.map)
run_status_2("--threads" ${DERAIL} report --out ${WORK}/report --threads -1)
run_status_2("--bogus" ${DERAIL} simulate --speed-kmh 100 --bogus)
run_status_2("input is required" ${DERAIL} replay)
run_status_2("--loop" ${DERAIL_HIL} replay ${SOURCE}/tests/golden/replay/straight_cruise_300.in.log --loop 0)
run_status_2("--lead-s" ${DERAIL_HIL} replay ${SOURCE}/tests/golden/replay/straight_cruise_300.in.log --lead-s nan)

# Ranges that keep a run bounded.
run_status_2("--step" ${DERAIL} sweep --step 1e-300)
run_status_2("--step 0.1: 7001 speeds from 0 to 700 km/h, more than 1001" ${DERAIL} sweep --from 0 --to 700 --step 0.1)
run_status_2("--settle-s" ${DERAIL} sweep --settle-s 1e308)
run_status_2("--window-s" ${DERAIL} sweep --window-s inf)
run_status_2("--window-s" ${DERAIL} sweep --window-s 1e-10)  # no tick in the window: statistics of nothing
run_status_2("--seconds" ${DERAIL} simulate --speed-kmh 100 --seconds 1e-10)  # 0 ticks: a summary of NaNs
run_status_2("--radius-m" ${DERAIL} sweep --radius-m nan)
run_status_2("--resolution" ${DERAIL} critical-speed --resolution 1e-300)
run_status_2("--to" ${DERAIL} critical-speed --to nan)
run_status_2("--transition-m" ${DERAIL} map build --transition-m nan --out ${WORK}/m.map)
run_status_2("--step" ${DERAIL} report --out ${WORK}/report --step 0)
if(EXISTS ${WORK}/report/README.md)
  message(FATAL_ERROR "derail report --step 0 wrote a report")
endif()
run_status_2("--timeline-every-s" ${DERAIL} replay ${SOURCE}/tests/golden/replay/straight_cruise_300.in.log --timeline-every-s nan)
run_status_2("--inclination: -5 is not 1:N" ${DERAIL} profile conicity --inclination -5)
# --seconds: finite and at least a tick, or absent; these ran for ever.
foreach(seconds -1 nan -inf 1e-10 0)
  run_status_2("--seconds" ${DERAIL} monitor --dds --seconds ${seconds})
endforeach()

# A contradiction is refused, not settled by the last word.
run_status_2("--set Kpz=hard and --set Kpz=soft contradict each other" ${DERAIL} simulate --speed-kmh 100 --set Kpz=hard
             --set Kpz=soft)
run_status_2("contradict each other" ${DERAIL} map build --set Csz=soft --set Csz=hard --out ${WORK}/m.map)

# A measured profile spans tens of mm (std::length_error, rc 134, at +-1e300 mm; 2.2 GB at +-1e6).
foreach(far 1e300 1e6)
  file(WRITE ${WORK}/w_${far}.csv "y_mm,z_mm\n-${far},0\n-1,0\n1,0\n${far},0\n")
  run_status_2("--wheel ${WORK}/w_${far}.csv:2: column 1 (y_mm)" ${DERAIL} profile conicity --wheel ${WORK}/w_${far}.csv)
  run_status_2("--rail ${WORK}/w_${far}.csv:2: column 1 (y_mm)" ${DERAIL} profile table --rail ${WORK}/w_${far}.csv)
endforeach()

# Scenarios: bounded by their keys (a storm at 1e-20 Hz: std::bad_alloc after 1.7 GB; 1e5 s:
# after 3.2 GB).
file(READ ${SOURCE}/hil/scenarios/crc_storm.toml storm)
string(REPLACE "name = \"crc_storm\"" "name = \"slow_storm\"" slow "${storm}")
string(REPLACE "rate_hz = 10000.0" "rate_hz = 1e-20" slow "${slow}")
file(WRITE ${WORK}/slow_storm.toml "${slow}")
run_status_2("slow_storm.toml: key 'fault[0].rate_hz'" ${DERAIL_HIL} generate ${WORK}/slow_storm.toml -o ${WORK}/x.log)
string(REPLACE "name = \"crc_storm\"" "name = \"long_storm\"" long "${storm}")
string(REGEX REPLACE "\nduration_s = [0-9.]+" "\nduration_s = 1e5" long "${long}")
file(WRITE ${WORK}/long_storm.toml "${long}")
run_status_2("long_storm.toml: key 'duration_s'" ${DERAIL_HIL} generate ${WORK}/long_storm.toml -o ${WORK}/x.log)
if(EXISTS ${WORK}/x.log)
  message(FATAL_ERROR "derail-hil generate wrote a log for a refused scenario")
endif()

# Standard output that cannot be written: status 1, for every command that prints to it.
if(EXISTS /dev/full)
  run_stdout_full(${DERAIL} --help)
  run_stdout_full(${DERAIL} params default)
  run_stdout_full(${DERAIL} profile conicity)
  run_stdout_full(${DERAIL} profile table)
  run_stdout_full(${DERAIL} profile table --csv -)
  run_stdout_full(${DERAIL} simulate --speed-kmh 100 --seconds 0.05)
  run_stdout_full(${DERAIL} simulate --speed-kmh 100 --seconds 0.05 --csv -)
  run_stdout_full(${DERAIL} sweep --from 200 --to 200 --step 25 --settle-s 6 --window-s 1)
  run_stdout_full(${DERAIL} critical-speed --from 300 --to 320 --resolution 10)
  run_stdout_full(${DERAIL} report --out ${WORK}/report)
  run_stdout_full(${DERAIL} config export --out ${WORK}/settings.bin)
  run_stdout_full(${DERAIL} map build --grid reduced --quality ideal --out ${WORK}/m.map)
  run_stdout_full(${DERAIL_HIL} generate ${SOURCE}/hil/scenarios/straight_cruise_300.toml -o ${WORK}/x.log)
  run_stdout_full(${DERAIL_HIL} evaluate ${SOURCE}/hil/scenarios/straight_cruise_300.toml
                  --input ${SOURCE}/hil/scenarios/straight_cruise_300.in.log --output ${SOURCE}/hil/scenarios/straight_cruise_300.out.log)
endif()
message(STATUS "every option is bounded, every CLI error exits 2, every write to standard output is checked")
