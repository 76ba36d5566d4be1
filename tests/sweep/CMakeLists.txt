bipednav_test(NAME bipednav_sweep_tests
  SOURCES test_manifest.cpp test_run_plan.cpp test_results_file.cpp test_process_pool.cpp test_slurm_job.cpp
  DEPS bipednav_tools_sweep
  LABELS unit)
