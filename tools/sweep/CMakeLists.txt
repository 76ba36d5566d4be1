# `bipednav sweep`: the manifest, the plan, the results files, the process pool that runs each
# run as its own process, the progress display and the Slurm job array.
bipednav_library(NAME bipednav_tools_sweep
  SOURCES
    manifest.cpp
    process_pool.cpp
    progress_display.cpp
    results_file.cpp
    run_plan.cpp
    slurm_job.cpp
    sweep_runner.cpp
  DEPS bipednav_sim_scenario bipednav_sim_reachability bipednav_sim_worldgen bipednav_tools_os
       nlohmann_json::nlohmann_json yaml-cpp)
