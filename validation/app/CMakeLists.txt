gsph_add_test(info_command_test LIBS gsph_commands)

# The malformed-input corpus: every file through the real `gsph`, exit code 2 and a named problem.
add_test(NAME BadInputs.CorpusRejectedWithExitCode2
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_test.py $<TARGET_FILE:gsph>
          ${GSPH_SOURCE_DIR}/validation/data/bad)
set_tests_properties(BadInputs.CorpusRejectedWithExitCode2 PROPERTIES LABELS unit TIMEOUT 600)

# A full output disk during a run: a clear error (exit 2), no temporaries, the archive readable.
add_test(NAME FullDisk.ClearErrorAndArchiveStaysReadable
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/full_disk_test.py $<TARGET_FILE:gsph>
          ${GSPH_SOURCE_DIR}/cases/free_fall.json)
set_tests_properties(FullDisk.ClearErrorAndArchiveStaysReadable PROPERTIES LABELS unit TIMEOUT 600)

# `gsph render` and `gsph fill` from their command lines: flag ranges, output paths, SH rotation.
gsph_add_test(command_inputs_test LIBS gsph_commands)
gsph_add_test(run_command_test LIBS gsph_commands)
# The fluid is the same for every covariance model (gaussian/covariance_models.h).
gsph_add_test(covariance_model_runs_test LIBS gsph_commands gsph_validation)

# `gsph validate --baseline/--ensemble`: verdicts and exit status end to end on a fast case.
gsph_add_test(validate_command_test LIBS gsph_commands)

# A small scene run of the real command (cases/default.json + small_scene_overrides.txt) into
# GSPH_SMALL_SCENE_RUN: the run directory the Python tests and the ParaView view test read.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/small_scene_overrides.txt small_scene_lines REGEX "^[^#]")
set(small_scene_sets "")
foreach(line ${small_scene_lines})
  string(APPEND small_scene_sets " --set ${line}")
endforeach()
add_test(NAME App.SmallSceneRun
  COMMAND ${CMAKE_COMMAND} -E env OMP_WAIT_POLICY=passive sh -c
          "rm -rf '${GSPH_SMALL_SCENE_RUN}' && '$<TARGET_FILE:gsph>' run '${GSPH_SOURCE_DIR}/cases/default.json' -o '${GSPH_SMALL_SCENE_RUN}' --quiet${small_scene_sets} > /dev/null")
set_tests_properties(App.SmallSceneRun PROPERTIES FIXTURES_SETUP small_scene_run LABELS unit TIMEOUT 300)

# The solver-change gate in CI: the fast cases against the committed baseline; exit 1 on a
# REGRESSION or a FLAKY check (docs/validation.md#baseline).
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/gate_cases.txt gate_cases REGEX "^[a-z]")
add_test(NAME Gate.FastCasesAgainstCommittedBaseline
  COMMAND $<TARGET_FILE:gsph> validate --baseline ${GSPH_SOURCE_DIR}/results/validation/metrics.jsonl ${gate_cases})
set_tests_properties(Gate.FastCasesAgainstCommittedBaseline PROPERTIES LABELS validation TIMEOUT 900
  ENVIRONMENT OMP_WAIT_POLICY=passive)

# The viscosity's gate (docs/validation.md#gate-rates): viscous_shear_wave alone, about 2 min for
# its 9 members, beside the fast cases rather than after them.
add_test(NAME Gate.ViscousShearWaveAgainstCommittedBaseline
  COMMAND $<TARGET_FILE:gsph> validate --baseline ${GSPH_SOURCE_DIR}/results/validation/metrics.jsonl viscous_shear_wave)
set_tests_properties(Gate.ViscousShearWaveAgainstCommittedBaseline PROPERTIES LABELS validation TIMEOUT 900
  ENVIRONMENT OMP_WAIT_POLICY=passive)

# A check known to fail in some members of its ensemble, pinned: the gate must fail through it
# alone, in no more members than measured (docs/validation.md#baseline).
add_test(NAME Gate.ConvergenceFlakyRowPinned
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/flaky_pin_test.py $<TARGET_FILE:gsph>
          ${GSPH_SOURCE_DIR}/results/validation/metrics.jsonl convergence divergence.asymptotic_contraction=2)
set_tests_properties(Gate.ConvergenceFlakyRowPinned PROPERTIES LABELS validation TIMEOUT 600
  ENVIRONMENT OMP_WAIT_POLICY=passive)
