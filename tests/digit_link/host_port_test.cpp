#include "sim/digit_link/host_port.hpp"

#include "sim/digit_link/digit_link_config.hpp"

#include <gtest/gtest.h>

namespace bipednav::sim {
namespace {

TEST(HostPort, HostAloneGetsTheDefaultPort) {
  auto hp = ParseHostPort("10.10.1.1");
  ASSERT_TRUE(hp.ok()) << hp.error();
  EXPECT_EQ(hp->host, "10.10.1.1");
  EXPECT_EQ(hp->port, 8080);
  auto named = ParseHostPort("digit-v3.local", 9000);
  ASSERT_TRUE(named.ok()) << named.error();
  EXPECT_EQ(named->host, "digit-v3.local");
  EXPECT_EQ(named->port, 9000);
}

TEST(HostPort, ExplicitPortsAndIpv6) {
  auto hp = ParseHostPort("localhost:18080");
  ASSERT_TRUE(hp.ok()) << hp.error();
  EXPECT_EQ(hp->host, "localhost");
  EXPECT_EQ(hp->port, 18080);
  auto v6 = ParseHostPort("[::1]:65535");
  ASSERT_TRUE(v6.ok()) << v6.error();
  EXPECT_EQ(v6->host, "::1");
  EXPECT_EQ(v6->port, 65535);
  EXPECT_EQ(v6->ToString(), "[::1]:65535");
  auto v6_default = ParseHostPort("[fe80::1]");
  ASSERT_TRUE(v6_default.ok()) << v6_default.error();
  EXPECT_EQ(v6_default->port, 8080);
  EXPECT_EQ(ParseHostPort("robot.:1")->host, "robot.");
}

TEST(HostPort, RejectsMalformedInput) {
  const char* bad[] = {"",          ":8080",          "host:",        "host:0",      "host:65536",
                       "host:80x",  "host:-1",        "bad host",     "a..b",        "-robot",
                       "robot-",    "::1",            "[::1",         "[::1]8080",   "[nothost]:1",
                       "300.1.1.1", "1.2.3",          "host:123456",  "h_st",        "ws://robot"};
  for (const char* text : bad) {
    auto hp = ParseHostPort(text);
    EXPECT_FALSE(hp.ok()) << "accepted '" << text << "'";
    if (!hp.ok()) {
      EXPECT_FALSE(hp.error().empty());
    }
  }
  auto out_of_range = ParseHostPort("robot:70000");
  ASSERT_FALSE(out_of_range.ok());
  EXPECT_NE(out_of_range.error().find("1..65535"), std::string::npos) << out_of_range.error();
  auto v6 = ParseHostPort("fe80::1:8080");
  ASSERT_FALSE(v6.ok());
  EXPECT_NE(v6.error().find("brackets"), std::string::npos) << v6.error();
  // A URL is not an IPv6 address: say that the scheme does not belong there.
  auto url = ParseHostPort("ws://127.0.0.1:8080");
  ASSERT_FALSE(url.ok());
  EXPECT_NE(url.error().find("without the 'ws://' scheme"), std::string::npos) << url.error();
  EXPECT_EQ(url.error().find("brackets"), std::string::npos) << url.error();
}

TEST(HostPort, ConfigForHostKeepsTheOtherSettings) {
  DigitLinkConfig base;
  base.watchdog_timeout = 0.3;
  auto c = DigitLinkConfigForHost("10.10.1.1", base);
  ASSERT_TRUE(c.ok()) << c.error();
  EXPECT_EQ(c->host, "10.10.1.1");
  EXPECT_EQ(c->port, 8080);
  EXPECT_EQ(c->watchdog_timeout, 0.3);
  auto p = DigitLinkConfigForHost("[::1]:9090");
  ASSERT_TRUE(p.ok()) << p.error();
  EXPECT_EQ(p->host, "::1");
  EXPECT_EQ(p->port, 9090);
  auto bad = DigitLinkConfigForHost("robot:http");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().rfind("'robot:http': ", 0), 0u) << bad.error();
}

}  // namespace
}  // namespace bipednav::sim
