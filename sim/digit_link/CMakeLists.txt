# DigitLink: the real Digit over Agility's JSON API (WebSocket, subprotocol json-v1-agility).
# websocketpp is header-only (Debian libwebsocketpp-dev) on standalone Asio (libasio-dev); both
# stay private to this library: its public headers include neither.
find_path(BIPEDNAV_WEBSOCKETPP_INCLUDE_DIR websocketpp/client.hpp REQUIRED)
find_path(BIPEDNAV_ASIO_INCLUDE_DIR asio.hpp REQUIRED)

# The message codec is pure (no sockets) and a library of its own: the fuzz target links it alone.
bipednav_library(NAME bipednav_sim_digit_link_messages
  SOURCES agility_messages.cpp
  DEPS bipednav_nav_common Eigen3::Eigen
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

bipednav_library(NAME bipednav_sim_digit_link
  SOURCES
    digit_link.cpp
    digit_link_config.cpp
    digit_session.cpp
    host_port.cpp
    request_ledger.cpp
    resolve_host.cpp
    world_alignment.cpp
    ws_client.cpp
  DEPS bipednav_sim_digit_link_messages bipednav_nav_common Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
target_include_directories(bipednav_sim_digit_link SYSTEM PRIVATE
  ${BIPEDNAV_WEBSOCKETPP_INCLUDE_DIR} ${BIPEDNAV_ASIO_INCLUDE_DIR})
