# Model tests: each file one property, with explicit tolerances.
set(MODEL_TESTS
  heuristic_creep_test
  hertz_contact_test
  kalker_table_test
  profile_contact_test
  batched_contact_test
  flange_climb_nadal_test
  roll_moment_balance_test
  curve_rate_damping_test
  static_equilibrium_test
  quasi_static_curving_test
  mirror_symmetry_test
  curve_geometry_test
  klingel_wavelength_test
  rk4_convergence_test
  model_robustness_test
  golden_hash_test
  parameter_sets_test
  deterministic_math_test
  tick_samples_test
)
foreach(t ${MODEL_TESTS})
  derail_add_gtest(${t} SOURCES ${t}.cpp LIBS derail_model LABELS model)
endforeach()
target_compile_definitions(golden_hash_test PRIVATE DERAIL_GOLDEN_DIR="${CMAKE_SOURCE_DIR}/tests/golden")
# The sub-step stability proofs are eigenvalues of the model's Jacobian: linear algebra that every
# other model test already runs sanitized, and 70 s of the sanitizer tests. Plain builds only.
if(NOT DERAIL_SANITIZE)
  derail_add_gtest(substep_stability_test SOURCES substep_stability_test.cpp LIBS derail_model LABELS model)
endif()

if(NOT DERAIL_SANITIZE)
  # Replaces malloc for the whole binary: incompatible with ASan, so only in plain builds.
  derail_add_gtest(no_heap_test SOURCES no_heap_test.cpp ${CMAKE_SOURCE_DIR}/tests/support/alloc_guard.cpp
                   LIBS derail_model LABELS model)
endif()
