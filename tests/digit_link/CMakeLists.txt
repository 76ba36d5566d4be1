# DigitLink tests against an in-process fake Digit (WebSocket server on 127.0.0.1, free port).
find_path(BIPEDNAV_TEST_WEBSOCKETPP_INCLUDE_DIR websocketpp/server.hpp REQUIRED)
find_path(BIPEDNAV_TEST_ASIO_INCLUDE_DIR asio.hpp REQUIRED)

bipednav_test(NAME bipednav_digit_link_test
  SOURCES
    agility_messages_test.cpp
    digit_link_failure_test.cpp
    digit_link_test.cpp
    fake_digit.cpp
    host_port_test.cpp
  DEPS bipednav_sim_digit_link nlohmann_json::nlohmann_json Threads::Threads
  LABELS unit
  TIMEOUT 60)
target_include_directories(bipednav_digit_link_test SYSTEM PRIVATE
  ${BIPEDNAV_TEST_WEBSOCKETPP_INCLUDE_DIR} ${BIPEDNAV_TEST_ASIO_INCLUDE_DIR})
