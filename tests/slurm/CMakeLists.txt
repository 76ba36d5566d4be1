# `bipednav sweep --slurm` against a real Slurm (label slurm): the single-node cluster of
# scripts/slurm-local.sh, which scripts/test.sh brings up before ctest and down after. Without a
# cluster the test is skipped (exit 77), except in CI (CI set), where that is a failure.
add_test(NAME slurm.job_array_report_equals_local
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/slurm_sweep_test.sh $<TARGET_FILE:bipednav> ${CMAKE_CURRENT_BINARY_DIR}/work)
set_tests_properties(slurm.job_array_report_equals_local PROPERTIES LABELS slurm TIMEOUT 600 SKIP_RETURN_CODE 77)
