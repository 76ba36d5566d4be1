bipednav_test(NAME social_force_test SOURCES social_force_test.cpp DEPS bipednav_sim_pedestrians LABELS unit)
# scripts/pedestrian-oracle.py against hand-worked encounters (Debian's python3 with numpy and yaml,
# both pulled in by python3-matplotlib).
add_test(NAME PedestrianOracle.KnownEncounters COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pedestrian_oracle_test.py)
set_tests_properties(PedestrianOracle.KnownEncounters PROPERTIES LABELS unit)
