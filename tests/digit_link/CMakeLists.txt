# DigitLink tests against an in-process fake Digit (WebSocket server on 127.0.0.1, free port).
# The fake is a library of its own so scenario tests elsewhere can drive a run against it.
find_path(BIPEDNAV_TEST_WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)
find_path(BIPEDNAV_TEST_ASIO_INCLUDE_DIR asio.hpp REQUIRED)

bipednav_library(NAME bipednav_fake_digit
  SOURCES fake_digit.cpp
  DEPS bipednav_nav_common Threads::Threads
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(bipednav_fake_digit SYSTEM PRIVATE
  ${BIPEDNAV_TEST_WEBSOCKETPP_INCLUDE_DIR} ${BIPEDNAV_TEST_ASIO_INCLUDE_DIR})

bipednav_test(NAME bipednav_digit_link_test
  SOURCES
    agility_messages_test.cpp
    digit_link_failure_test.cpp
    digit_link_test.cpp
    host_port_test.cpp
    world_alignment_test.cpp
  DEPS bipednav_sim_digit_link bipednav_fake_digit nlohmann_json::nlohmann_json
  LABELS unit
  TIMEOUT 60)

# Closed loop through the program: `bipednav run --controller digit` against the fake Digit.
bipednav_program_test(NAME bipednav_digit_closed_loop_test
  SOURCES digit_closed_loop_test.cpp
  DEPS bipednav_fake_digit nlohmann_json::nlohmann_json
  LABELS sim TIMEOUT 300)
