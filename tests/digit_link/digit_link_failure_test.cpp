// DigitLink failure handling: refused / unreachable / misbehaving robots must give clear errors,
// never a crash or a hang, and a robot that was walking is always sent a stop.
#include <arpa/inet.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <thread>

#include "tests/digit_link/link_test_util.hpp"
#include "tests/digit_link/trickle_server.hpp"

namespace bipednav::sim::digit_test {
namespace {

using ::testing::HasSubstr;

/// A TCP port on 127.0.0.1 with nothing listening (bound once by the OS, then released).
int UnusedPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  addr.sin_port = 0;
  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof(addr));
  socklen_t len = sizeof(addr);
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  close(fd);
  return ntohs(addr.sin_port);
}

/// Drives the link (commanding `command` every step, like a navigator that keeps going) until
/// Update() reports a failure.
bool EndsWithFailure(DigitLink& link, double limit_s, ControllerStatus* status,
                     const Twist2D& command = Twist2D{}) {
  return Drive(link, limit_s, [&](double) { link.SetVelocityCommand(command, 0.0); }, [&] {
    *status = link.Update(0.0);
    return !status->ok;
  });
}

TEST(DigitLinkFailure, InvalidConfigIsRejectedWithTheFieldName) {
  DigitLinkConfig c;
  c.host = "bad host";
  auto r = DigitLink::Create(c);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("host"));
  c = DigitLinkConfig{};
  c.watchdog_timeout = 0.0;
  r = DigitLink::Create(c);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("watchdog_timeout"));
  c = DigitLinkConfig{};
  c.port = 70000;
  EXPECT_THAT(DigitLink::Create(c).error(), HasSubstr("port"));
}

TEST(DigitLinkFailure, RefusedConnection) {
  DigitLinkConfig c;
  c.port = UnusedPort();
  auto r = DigitLink::Create(c);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("127.0.0.1:" + std::to_string(c.port)));
  EXPECT_THAT(r.error(), HasSubstr("refused"));
}

TEST(DigitLinkFailure, UnknownHost) {
  DigitLinkConfig c;
  c.host = "no-such-digit.invalid";  // RFC 2606: never resolves
  c.connect_timeout = 1.0;
  auto r = DigitLink::Create(c);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("no-such-digit.invalid"));
  EXPECT_THAT(r.error(), HasSubstr("resolve"));
}

TEST(DigitLinkFailure, ServerWithoutTheAgilitySubprotocol) {
  FakeDigit fake;
  fake.SetSelectSubprotocol(false);
  auto r = DigitLink::Create(FakeConfig(fake));
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("json-v1-agility"));
  EXPECT_TRUE(fake.SawSubprotocol());  // the client did offer it
}

TEST(DigitLinkFailure, PrivilegeNeverGrantedTimesOut) {
  FakeDigit fake;
  fake.SetPrivilegeMode(FakeDigit::PrivilegeMode::kSilent);
  DigitLinkConfig c = FakeConfig(fake);
  c.privilege_timeout = 0.3;
  auto r = DigitLink::Create(c);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("change-action-command"));
  EXPECT_THAT(r.error(), HasSubstr("not granted within 0.3 s"));
  EXPECT_THAT(r.error(), HasSubstr("no privileges reply"));
  EXPECT_EQ(fake.PrivilegeRequests(), 1);
  EXPECT_TRUE(fake.Moves().empty());  // no command without the privilege
}

TEST(DigitLinkFailure, PrivilegeDenied) {
  FakeDigit fake;
  fake.SetPrivilegeMode(FakeDigit::PrivilegeMode::kDeny);
  DigitLinkConfig c = FakeConfig(fake);
  c.privilege_timeout = 0.3;
  auto r = DigitLink::Create(c);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("not held"));
}

TEST(DigitLinkFailure, PrivilegeErrorReply) {
  FakeDigit fake;
  fake.SetPrivilegeMode(FakeDigit::PrivilegeMode::kError);
  auto r = DigitLink::Create(FakeConfig(fake));
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("operator tablet holds control"));
}

TEST(DigitLinkFailure, MalformedHandshakeReplies) {
  FakeDigit fake;
  fake.SetPrivilegeMode(FakeDigit::PrivilegeMode::kMalformed);
  DigitLinkConfig c = FakeConfig(fake);
  c.privilege_timeout = 5.0;
  c.max_consecutive_bad_messages = 3;
  auto r = DigitLink::Create(c);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("malformed"));
}

TEST(DigitLinkFailure, SlowRepliesStillWork) {
  FakeDigit fake;
  fake.SetReplyDelay(std::chrono::milliseconds(150));
  auto created = DigitLink::Create(FakeConfig(fake));
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  EXPECT_TRUE(Drive(link, 3.0, [&](double) { link.SetVelocityCommand(Twist2D{0.3, 0.0, 0.0}, 0.0); },
                    [&] { return PositionOf(link).x() > 0.02; }));
  EXPECT_TRUE(link.Update(0.0).ok);
}

TEST(DigitLinkFailure, RepliesSlowerThanThePrivilegeTimeout) {
  FakeDigit fake;
  fake.SetReplyDelay(std::chrono::milliseconds(600));
  DigitLinkConfig c = FakeConfig(fake);
  c.privilege_timeout = 0.2;
  auto r = DigitLink::Create(c);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("not granted within"));
}

TEST(DigitLinkFailure, DroppedConnectionEndsTheRunWithAClearMessage) {
  FakeDigit fake;
  auto created = DigitLink::Create(FakeConfig(fake));
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  link.SetVelocityCommand(Twist2D{0.2, 0.0, 0.0}, 0.0);
  fake.DropConnections();
  ControllerStatus status;
  ASSERT_TRUE(EndsWithFailure(link, 3.0, &status));
  EXPECT_THAT(status.message, HasSubstr("connection to Digit at 127.0.0.1:" + std::to_string(fake.port()) + " lost"));
  EXPECT_FALSE(link.Stats().connected);
  link.Stop(0.0);  // best effort, must not throw or hang
  EXPECT_FALSE(link.Update(0.0).ok);
}

TEST(DigitLinkFailure, RobotSilenceStopsTheRobotAndFails) {
  FakeDigit fake;
  DigitLinkConfig c = FakeConfig(fake);
  c.robot_watchdog_timeout = 0.2;  // the default: the robot-side watchdog under test
  c.watchdog_timeout = 2.0;        // the navigator keeps commanding: only the robot side may stop it
  auto created = DigitLink::Create(c);
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  link.SetVelocityCommand(Twist2D{0.2, 0.0, 0.0}, 0.0);
  ASSERT_TRUE(Drive(link, 1.0, [&](double) { link.SetVelocityCommand(Twist2D{0.2, 0.0, 0.0}, 0.0); },
                    [&] { return LastVelocity(fake).vx == 0.2; }));
  fake.SetKinematicsMode(FakeDigit::KinematicsMode::kSilent);
  ControllerStatus status;
  ASSERT_TRUE(EndsWithFailure(link, 3.0, &status, Twist2D{0.2, 0.0, 0.0}));
  EXPECT_THAT(status.message, HasSubstr("went silent"));
  EXPECT_THAT(status.message, HasSubstr("robot-side watchdog 0.2 s"));
  // The navigator kept commanding (no navigator-side watchdog), yet the last command is a stop.
  EXPECT_TRUE(Drive(link, 1.0, [](double) {}, [&] { return LastVelocity(fake).vx == 0.0; }));
  EXPECT_EQ(link.Stats().watchdog_trips, 0);
}

TEST(DigitLinkFailure, RefusedMotionCommandStopsAndFails) {
  FakeDigit fake;
  DigitLinkConfig c = FakeConfig(fake);
  c.watchdog_timeout = 2.0;  // only the failure path may stop the robot here
  auto created = DigitLink::Create(c);
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  fake.SetRefuseMoves(true);
  link.SetVelocityCommand(Twist2D{0.2, 0.0, 0.0}, 0.0);
  ControllerStatus status;
  ASSERT_TRUE(EndsWithFailure(link, 3.0, &status, Twist2D{0.2, 0.0, 0.0}));
  EXPECT_THAT(status.message, HasSubstr("refused action-move: action-move rejected: robot is not standing"));
  EXPECT_GE(link.Stats().error_replies, 1);
  EXPECT_TRUE(Drive(link, 1.0, [](double) {}, [&] { return LastVelocity(fake).vx == 0.0; }));
  EXPECT_EQ(link.Stats().watchdog_trips, 0);
}

TEST(DigitLinkFailure, ErrorAboutAKinematicsQueryIsAWarning) {
  FakeDigit fake;
  auto created = DigitLink::Create(FakeConfig(fake));
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  fake.SetKinematicsMode(FakeDigit::KinematicsMode::kErrorOnce);
  ASSERT_TRUE(Drive(link, 2.0, [](double) {}, [&] { return link.Stats().error_replies == 1; }));
  const auto replies = link.Stats().kinematics_replies;
  ASSERT_TRUE(Drive(link, 2.0, [](double) {}, [&] { return link.Stats().kinematics_replies > replies + 2; }));
  EXPECT_TRUE(link.Update(0.0).ok);
  EXPECT_THAT(link.Stats().last_warning, HasSubstr("answered get-object-kinematics with an error: kinematics unavailable"));
}

TEST(DigitLinkFailure, ErrorTiedToNoRequestIsAWarning) {
  FakeDigit fake;
  auto created = DigitLink::Create(FakeConfig(fake));
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  fake.SendRaw(R"(["error", {"info": "minor trouble"}])");
  fake.SendRaw(R"(["error", {"info": "about something old"}, 999999])");
  ASSERT_TRUE(Drive(link, 2.0, [](double) {}, [&] { return link.Stats().error_replies == 2; }));
  EXPECT_TRUE(link.Update(0.0).ok);
  EXPECT_THAT(link.Stats().last_warning, HasSubstr("not tied to a request of ours: about something old"));
}

TEST(DigitLinkFailure, DeeplyNestedMessageIsMalformedNotACrash) {
  FakeDigit fake;
  auto created = DigitLink::Create(FakeConfig(fake));
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  fake.SendRaw("[\"robot-status\", {\"x\": " + std::string(100000, '[') + std::string(100000, ']') + "}]");
  ASSERT_TRUE(Drive(link, 2.0, [](double) {}, [&] { return link.Stats().malformed_messages == 1; }));
  EXPECT_TRUE(link.Update(0.0).ok);
  EXPECT_THAT(link.Stats().last_warning, HasSubstr("nested deeper than 32 levels"));
}

TEST(DigitLinkFailure, SendsOnlyTheMessagesTheLinkNeedsEachWithAReference) {
  FakeDigit fake;
  {
    auto created = DigitLink::Create(FakeConfig(fake));
    ASSERT_TRUE(created.ok()) << created.error();
    DigitLink& link = **created;
    Drive(link, 0.3, [&](double) { link.SetVelocityCommand(Twist2D{0.1, 0.0, 0.0}, 0.0); }, [] { return false; });
  }
  const auto types = fake.ReceivedTypes();
  ASSERT_FALSE(types.empty());
  for (const std::string& t : types) {
    EXPECT_TRUE(t == "request-privilege" || t == "action-move" || t == "get-object-kinematics") << t;
  }
  EXPECT_TRUE(fake.Violations().empty()) << fake.Violations().front();  // every request had a reference
}

TEST(DigitLinkFailure, MalformedAndUnexpectedMessagesAreToleratedThenFatal) {
  FakeDigit fake;
  DigitLinkConfig c = FakeConfig(fake);
  c.max_consecutive_bad_messages = 3;
  auto created = DigitLink::Create(c);
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  fake.SendRaw("{this is not json");
  fake.SendRaw(R"(["action-status-changed", {"status": "running"}])");
  ASSERT_TRUE(Drive(link, 2.0, [](double) {}, [&] {
    const auto s = link.Stats();
    return s.malformed_messages == 1 && s.unexpected_messages == 1;
  }));
  EXPECT_TRUE(link.Update(0.0).ok);
  EXPECT_THAT(link.Stats().last_warning, HasSubstr("malformed JSON"));
  // Garbage kinematics replies, forever: give up after 3 in a row.
  fake.SetKinematicsMode(FakeDigit::KinematicsMode::kMalformed);
  ControllerStatus status;
  ASSERT_TRUE(EndsWithFailure(link, 3.0, &status));
  EXPECT_THAT(status.message, HasSubstr("3 malformed messages in a row"));
}

TEST(DigitLinkFailure, PrivilegeRevokedMidRun) {
  FakeDigit fake;
  auto created = DigitLink::Create(FakeConfig(fake));
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  fake.SendRaw(R"(["privileges", {"privileges": [{"privilege": "change-action-command", "has": false}]}])");
  ControllerStatus status;
  ASSERT_TRUE(EndsWithFailure(link, 3.0, &status));
  EXPECT_THAT(status.message, HasSubstr("revoked"));
}

TEST(DigitLinkFailure, SessionClosedRightAfterOpening) {
  FakeDigit fake;
  fake.SetCloseOnOpen(true);
  auto r = DigitLink::Create(FakeConfig(fake));
  ASSERT_FALSE(r.ok());
  // Closed in the opening handshake or right after it, depending on which side is faster.
  EXPECT_THAT(r.error(), HasSubstr("connection closed"));
  EXPECT_THAT(r.error(), HasSubstr("robot shutting down"));
}

TEST(DigitLinkFailure, TrickledHandshakeTimesOut) {
  TrickleServer trickle;  // accepts, then sends an HTTP response one byte at a time
  DigitLinkConfig c;
  c.port = trickle.port();
  c.connect_timeout = 0.5;
  auto r = DigitLink::Create(c);
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("127.0.0.1:" + std::to_string(trickle.port())));
  EXPECT_THAT(r.error(), HasSubstr("timed out"));
}

TEST(DigitLinkFailure, StopFlagEndsTheHandshakeEarly) {
  FakeDigit fake;
  fake.SetPrivilegeMode(FakeDigit::PrivilegeMode::kSilent);
  DigitLinkConfig c = FakeConfig(fake);
  c.privilege_timeout = 30.0;
  std::atomic<bool> stop{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    stop = true;
  });
  auto r = DigitLink::Create(c, &stop);
  stopper.join();
  ASSERT_FALSE(r.ok());
  EXPECT_THAT(r.error(), HasSubstr("stopped during the privilege request"));
}

TEST(DigitLinkFailure, ReconnectsAfterADropWhenConfigured) {
  FakeDigit fake;
  DigitLinkConfig c = FakeConfig(fake);
  c.reconnect = true;
  c.reconnect_initial_backoff = 0.05;
  auto created = DigitLink::Create(c);
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  fake.DropConnections();
  ASSERT_TRUE(Drive(link, 5.0, [](double) {}, [&] { return link.Stats().reconnects == 1; }));
  EXPECT_TRUE(link.Update(0.0).ok);
  EXPECT_EQ(fake.Connections(), 2);
  EXPECT_EQ(fake.PrivilegeRequests(), 2);
  EXPECT_THAT(link.Stats().last_warning, HasSubstr("reconnected"));
  // Commands flow again on the new session.
  EXPECT_TRUE(Drive(link, 2.0, [&](double) { link.SetVelocityCommand(Twist2D{0.25, 0.0, 0.0}, 0.0); },
                    [&] { return LastVelocity(fake).vx == 0.25 && fake.Moves().back().privileged; }));
}

TEST(DigitLinkFailure, GivesUpAfterTheLastReconnectAttempt) {
  FakeDigit fake;
  DigitLinkConfig c = FakeConfig(fake);
  c.reconnect = true;
  c.reconnect_initial_backoff = 0.05;
  c.reconnect_max_backoff = 0.1;
  c.reconnect_max_attempts = 3;
  auto created = DigitLink::Create(c);
  ASSERT_TRUE(created.ok()) << created.error();
  DigitLink& link = **created;
  fake.StopListening();
  fake.DropConnections();
  ControllerStatus status;
  ASSERT_TRUE(EndsWithFailure(link, 10.0, &status));
  EXPECT_THAT(status.message, HasSubstr("lost"));
  EXPECT_THAT(status.message, HasSubstr("reconnection failed after 3 attempt(s)"));
  EXPECT_THAT(status.message, HasSubstr("refused"));
}

}  // namespace
}  // namespace bipednav::sim::digit_test
