# End-to-end checks of `derail simulate` (run by ctest with -DDERAIL=<exe> -DWORK=<dir>).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run_ok)
  execute_process(COMMAND ${DERAIL} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "derail ${ARGN} failed (${rc}): ${err}")
  endif()
  set(OUT "${out}" PARENT_SCOPE)
endfunction()

function(run_fails expected_text)
  execute_process(COMMAND ${DERAIL} ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(rc EQUAL 0)
    message(FATAL_ERROR "derail ${ARGN} should have failed")
  endif()
  string(FIND "${err}" "${expected_text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "derail ${ARGN}: expected '${expected_text}' in the error, got: ${err}")
  endif()
endfunction()

# Same arguments, same bytes: two runs of 60 s on a curve, heuristic creep, with an initial offset.
set(args simulate --speed-kmh 320 --radius-m -4000 --cant-mm 120 --seconds 60 --y0-mm 4 --every 2)
run_ok(${args} --csv ${WORK}/a.csv)
run_ok(${args} --csv ${WORK}/b.csv)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/a.csv ${WORK}/b.csv RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "two identical runs wrote different CSV files")
endif()
file(STRINGS ${WORK}/a.csv lines)
list(LENGTH lines n)
if(NOT n EQUAL 6002)  # header + t = 0 + 12000 ticks / 2
  message(FATAL_ERROR "expected 6002 CSV lines, got ${n}")
endif()
list(GET lines 0 header)
string(FIND "${header}" "t_s,speed_mps,Y_1L_N,Q_1L_N,dq_1L,Y_1R_N" at)
if(NOT at EQUAL 0)
  message(FATAL_ERROR "unexpected CSV header: ${header}")
endif()

# CSV to standard output equals the file.
run_ok(${args} --csv -)
file(READ ${WORK}/a.csv from_file)
if(NOT "${OUT}" STREQUAL "${from_file}")
  message(FATAL_ERROR "--csv - and --csv FILE differ")
endif()

# The human summary.
run_ok(simulate --speed-kmh 300 --radius-m 6000 --cant-mm 150 --seconds 2)
foreach(text "worst Y/Q" "largest wheel unloading" "   1R ")
  string(FIND "${OUT}" "${text}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "summary lacks '${text}': ${OUT}")
  endif()
endforeach()

# A parameter file written by `derail params` loads and gives the same bytes as the built-in set.
run_ok(params manchester)
file(WRITE ${WORK}/manchester.toml "${OUT}")
run_ok(simulate --speed-kmh 200 --radius-m 2000 --seconds 5 --vehicle manchester --csv ${WORK}/m1.csv)
run_ok(simulate --speed-kmh 200 --radius-m 2000 --seconds 5 --vehicle ${WORK}/manchester.toml --csv ${WORK}/m2.csv)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/m1.csv ${WORK}/m2.csv RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the TOML copy of the manchester set gives different results")
endif()

# Bad input: clear errors, non-zero exit, and no half-written file.
run_fails("--speed-kmh" simulate --speed-kmh -5)
run_fails("--radius-m" simulate --speed-kmh 100 --radius-m 10)
run_fails("--set 'Kpz=medium'" simulate --speed-kmh 100 --set Kpz=medium)
run_fails("--creep 'fastsim'" simulate --speed-kmh 100 --creep fastsim)
file(WRITE ${WORK}/bad.toml "carbody_mass_kg = -1\n")
run_fails("bad.toml: carbody_mass_kg = -1: outside the plausible range [1000, 200000] kg" simulate --speed-kmh 100 --vehicle ${WORK}/bad.toml)
file(WRITE ${WORK}/bad_key.toml "carbody_mass = 29000\n")
run_fails("bad_key.toml: key 'carbody_mass': unknown key" simulate --speed-kmh 100 --vehicle ${WORK}/bad_key.toml)

# The hardening issue's vehicle: `derail params default` with a carbody mass of 5e-324 kg (it
# passed "> 0"). simulate refuses it (status 2) naming the key and the range, and so does the
# monitor: `derail replay --config` with the file as its vehicle does not start.
run_ok(params default)
string(REGEX REPLACE "\ncarbody_mass_kg = [^\n]*" "\ncarbody_mass_kg = 5e-324" denormal "${OUT}")
file(WRITE ${WORK}/denormal.toml "${denormal}")
set(implausible "carbody_mass_kg = 5e-324: outside the plausible range [1000, 200000] kg")
execute_process(COMMAND ${DERAIL} simulate --speed-kmh 200 --radius-m 700 --cant-mm 100 --seconds 2 --vehicle ${WORK}/denormal.toml
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "${implausible}" at)
if(NOT rc EQUAL 2 OR at EQUAL -1)
  message(FATAL_ERROR "simulate with the 5e-324 kg carbody: status ${rc} (expected 2), ${err}")
endif()
file(WRITE ${WORK}/denormal_monitor.toml "[vehicle]\nset = \"${WORK}/denormal.toml\"\n[prediction]\nenabled = false\n")
file(WRITE ${WORK}/empty.log "")
execute_process(COMMAND ${DERAIL} replay ${WORK}/empty.log --config ${WORK}/denormal_monitor.toml --quiet
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(FIND "${err}" "${implausible}" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "derail replay --config with the 5e-324 kg carbody: status ${rc}, ${out} ${err}")
endif()
run_fails("cannot create" simulate --speed-kmh 100 --seconds 1 --csv ${WORK}/no/such/dir/out.csv)
if(EXISTS ${WORK}/no/such/dir/out.csv.tmp)
  message(FATAL_ERROR "a temporary file was left behind")
endif()

# Track irregularities: same seed, same bytes; another seed, another track; measured CSV; bad CSV.
set(irr simulate --speed-kmh 250 --radius-m 4000 --cant-mm 100 --seconds 5 --irregularity german-low)
run_ok(${irr} --seed 3 --csv ${WORK}/i3a.csv)
run_ok(${irr} --seed 3 --csv ${WORK}/i3b.csv)
run_ok(${irr} --seed 4 --csv ${WORK}/i4.csv)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/i3a.csv ${WORK}/i3b.csv RESULT_VARIABLE same)
if(NOT same EQUAL 0)
  message(FATAL_ERROR "the same irregularity seed gave different results")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/i3a.csv ${WORK}/i4.csv RESULT_VARIABLE same)
if(same EQUAL 0)
  message(FATAL_ERROR "different irregularity seeds gave the same results")
endif()
file(WRITE ${WORK}/measured.csv "distance_m,left_lateral_mm,right_lateral_mm,left_vertical_mm,right_vertical_mm\n0,0,0,0,0\n50,2,2,1,-1\n100,0,0,0,0\n")
run_ok(simulate --speed-kmh 150 --seconds 3 --irregularity ${WORK}/measured.csv --csv ${WORK}/measured_run.csv)
file(WRITE ${WORK}/bad_measured.csv "distance_m,left_lateral_mm,right_lateral_mm,left_vertical_mm,right_vertical_mm\n0,0,0,0,0\n50,2,x,1,-1\n")
run_fails("bad_measured.csv:3" simulate --speed-kmh 150 --irregularity ${WORK}/bad_measured.csv)

# The contact model: conical on request; an unknown one is refused by name.
run_ok(simulate --speed-kmh 200 --radius-m 2000 --seconds 1 --contact conical)
string(FIND "${OUT}" "conical contact" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the summary does not name the conical contact: ${OUT}")
endif()
run_ok(simulate --speed-kmh 200 --radius-m 2000 --seconds 1)
string(FIND "${OUT}" "profile contact" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the default contact is not the profile one: ${OUT}")
endif()
run_fails("--contact 'wedge'" simulate --speed-kmh 100 --contact wedge)

# A run whose vehicle leaves the rails (R 700 m, 100 mm cant, 300 km/h: far past the lift speed)
# stops at the model's reset: the last CSV row is the reset tick's, not a restart from rest. The
# run is invalid: status 3, and said so.
execute_process(COMMAND ${DERAIL} simulate --speed-kmh 300 --radius-m 700 --cant-mm 100 --seconds 30
                        --csv ${WORK}/reset.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 3)
  message(FATAL_ERROR "the run to the reset: status ${rc}, expected 3 (an invalid run): ${err}")
endif()
string(REGEX MATCH "model reset at t = [0-9.]+ s: the run is invalid" said "${err}")
if(NOT said)
  message(FATAL_ERROR "no reset reported: ${err}")
endif()
# The summary of such a run: the reset, and no worst Y/Q (least of all "below the limit").
execute_process(COMMAND ${DERAIL} simulate --speed-kmh 300 --radius-m 700 --cant-mm 100 --seconds 30
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "model reset at t = [0-9.]+ s: the run is invalid" said "${out}")
string(FIND "${out}" "worst Y/Q" worst)
string(FIND "${out}" "below" below)
if(NOT rc EQUAL 3 OR NOT said OR NOT worst EQUAL -1 OR NOT below EQUAL -1)
  message(FATAL_ERROR "the summary of a reset run (status ${rc}): ${out}")
endif()
file(STRINGS ${WORK}/reset.csv reset_lines)
list(LENGTH reset_lines n)
if(NOT n LESS 6002)  # header + t = 0 + 30 s of ticks: the run stopped before the end
  message(FATAL_ERROR "the run went on after the reset (${n} CSV lines)")
endif()
list(GET reset_lines -1 last)
string(FIND "${last}" "reset" at)
if(at EQUAL -1)
  message(FATAL_ERROR "the last row is not the reset tick's: ${last}")
endif()

# derail sweep marks a case whose model reset: the row says so, with no Y/Q of it.
execute_process(COMMAND ${DERAIL} sweep --from 300 --to 300 --step 25 --radius-m 700 --cant-mm 100 --settle-s 6 --window-s 1
                        --threads 1 --csv ${WORK}/sweep_reset.csv
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REGEX MATCH "300 km/h +nominal +heuristic +model reset at t = [0-9.]+ s: the run is invalid" said "${out}")
if(NOT rc EQUAL 0 OR NOT said)
  message(FATAL_ERROR "derail sweep with a reset case (status ${rc}): ${out} ${err}")
endif()
file(STRINGS ${WORK}/sweep_reset.csv sweep_lines)
list(GET sweep_lines 1 row)
if(NOT row MATCHES ",1,[0-9]+\\.[0-9][0-9][0-9]$")
  message(FATAL_ERROR "the CSV row of the reset case does not carry its reset time: ${row}")
endif()
