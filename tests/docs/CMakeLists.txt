# The documentation checked against the code: no tracked file names the design notes that live
# outside the repository, the scenario example of docs/scenario-format.md passes `bipednav check`,
# docs/cli.md names every subcommand and option of `--help`, docs/metrics.md every metrics key,
# and relative links between the docs resolve.
bipednav_program_test(NAME bipednav_docs_tests
  SOURCES test_docs.cpp
  DEPS bipednav_sim_metrics nlohmann_json::nlohmann_json
  LABELS unit)
