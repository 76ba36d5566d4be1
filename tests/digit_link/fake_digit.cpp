#include "tests/digit_link/fake_digit.hpp"

#ifndef ASIO_STANDALONE
#define ASIO_STANDALONE  // websocketpp on standalone Asio, no Boost
#endif
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>

namespace bipednav::sim::digit_test {

using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
using Clock = std::chrono::steady_clock;
using nlohmann::json;

namespace {
constexpr const char* kSubprotocol = "json-v1-agility";
constexpr const char* kPrivilege = "change-action-command";

/// `[type, fields]`, or `[type, fields, ref]` when the request had a reference number.
std::string WithRef(const char* type, json fields, const json& ref) {
  json frame = json::array({type, std::move(fields)});
  if (!ref.is_null()) frame.push_back(ref);
  return frame.dump();
}
std::string Privileges(bool has, const json& ref) {
  return WithRef("privileges", {{"privileges", json::array({{{"privilege", kPrivilege}, {"has", has}, {"priority", 0}}})}},
                 ref);
}
std::string ErrorFrame(const std::string& info, const json& ref) { return WithRef("error", {{"info", info}}, ref); }
const std::string kMalformed = "[\"privileges\", {\"privileges\": [tru";
}  // namespace

struct FakeDigit::Impl {
  Server server;
  std::thread io;
  std::uint16_t port = 0;

  mutable std::mutex mu;
  PrivilegeMode privilege_mode = PrivilegeMode::kGrant;
  KinematicsMode kinematics_mode = KinematicsMode::kAnswer;
  std::chrono::milliseconds delay{0};
  bool select_subprotocol = true;
  bool refuse_moves = false;
  bool close_on_open = false;
  double time_scale = 1.0;
  std::vector<std::string> received_types;

  Pose2D pose;
  Twist2D command;
  Clock::time_point integrated = Clock::now();
  std::map<Hdl, bool, std::owner_less<Hdl>> privileged;  // open connections
  std::vector<Move> moves;
  int connections = 0;
  int privilege_requests = 0;
  int kinematics_queries = 0;
  bool saw_subprotocol = true;
  std::vector<std::string> violations;

  // Exact integration of a constant body-frame twist (locked by caller).
  void Integrate(Clock::time_point now) {
    const double dt = std::chrono::duration<double>(now - integrated).count() * time_scale;
    integrated = now;
    if (dt <= 0.0) return;
    const double w = command.wz;
    const double th = w * dt;
    double fx = dt;    // sin(th)/w
    double gx = 0.0;   // (1 - cos(th))/w
    if (std::abs(w) > 1e-12) {
      fx = std::sin(th) / w;
      gx = (1.0 - std::cos(th)) / w;
    }
    const double bx = fx * command.vx - gx * command.vy;  // body-frame displacement
    const double by = gx * command.vx + fx * command.vy;
    const double c = std::cos(pose.yaw);
    const double s = std::sin(pose.yaw);
    pose.x += c * bx - s * by;
    pose.y += s * bx + c * by;
    pose.yaw = NormalizeAngle(pose.yaw + th);
  }

  void Reply(Hdl hdl, const std::string& text) {
    std::chrono::milliseconds d;
    {
      std::lock_guard<std::mutex> lock(mu);
      d = delay;
    }
    if (d.count() == 0) {
      websocketpp::lib::error_code ec;
      server.send(hdl, text, websocketpp::frame::opcode::text, ec);
      return;
    }
    auto timer = std::make_shared<asio::steady_timer>(server.get_io_service(), d);
    timer->async_wait([this, hdl, text, timer](const asio::error_code& ec) {
      if (ec) return;
      websocketpp::lib::error_code send_ec;
      server.send(hdl, text, websocketpp::frame::opcode::text, send_ec);
    });
  }

  std::string PrivilegeReply(PrivilegeMode mode, bool has, const json& ref) {
    switch (mode) {
      case PrivilegeMode::kGrant: return Privileges(has, ref);
      case PrivilegeMode::kDeny: return Privileges(false, ref);
      case PrivilegeMode::kError: return ErrorFrame("privilege request refused: the operator tablet holds control", ref);
      case PrivilegeMode::kMalformed: return kMalformed;
      case PrivilegeMode::kSilent: break;
    }
    return "";
  }

  void OnMessage(Hdl hdl, const std::string& payload) {
    const json doc = json::parse(payload, nullptr, false);
    std::string reply;
    {
      std::lock_guard<std::mutex> lock(mu);
      if (!doc.is_array() || doc.size() < 2 || !doc[0].is_string() || !doc[1].is_object()) {
        violations.push_back("not a [type, {fields}] message: " + payload);
        return;
      }
      const std::string type = doc[0].get<std::string>();
      const json& f = doc[1];
      const json ref = doc.size() >= 3 ? doc[2] : json();
      received_types.push_back(type);
      if (ref.is_null()) violations.push_back("request without a reference number: " + payload);
      bool& has = privileged[hdl];
      if (type == "request-privilege") {
        ++privilege_requests;
        if (f.value("privilege", "") != kPrivilege || !f.contains("priority") || !f["priority"].is_number()) {
          violations.push_back("bad request-privilege: " + payload);
        }
        if (privilege_mode == PrivilegeMode::kGrant) has = true;
        reply = PrivilegeReply(privilege_mode, has, ref);
      } else if (type == "action-move") {
        const json v = f.contains("velocity") ? f["velocity"].value("rpyxyz", json()) : json();
        if (!v.is_array() || v.size() != 6 || v[0] != 0.0 || v[1] != 0.0 || v[5] != 0.0) {
          violations.push_back("bad action-move: " + payload);
          return;
        }
        Integrate(Clock::now());
        const Twist2D asked{v[3].get<double>(), v[4].get<double>(), v[2].get<double>()};
        moves.push_back(Move{asked, has, Clock::now()});
        if (has && !refuse_moves) command = asked;  // a real robot ignores commands without the privilege
        if (!has) {
          violations.push_back("action-move without the privilege");
          reply = ErrorFrame("action-move requires the change-action-command privilege", ref);
        } else if (refuse_moves) {
          reply = ErrorFrame("action-move rejected: robot is not standing", ref);
        }
      } else if (type == "get-object-kinematics") {
        ++kinematics_queries;
        const bool base = f.contains("object") && f["object"].value("robot-frame", "") == "base";
        const bool world = f.contains("relative-to") && f["relative-to"].value("special-frame", "") == "world";
        if (!base || !world) violations.push_back("unexpected kinematics query: " + payload);
        Integrate(Clock::now());
        switch (kinematics_mode) {
          case KinematicsMode::kAnswer:
            reply = WithRef("object-kinematics", {{"transform", {{"rpyxyz", {0.0, 0.0, pose.yaw, pose.x, pose.y, 1.0}}}}},
                            ref);
            break;
          case KinematicsMode::kErrorOnce:
            kinematics_mode = KinematicsMode::kAnswer;
            [[fallthrough]];
          case KinematicsMode::kError: reply = ErrorFrame("kinematics unavailable: localization lost", ref); break;
          case KinematicsMode::kMalformed: reply = "[\"object-kinematics\", {\"transform\": {\"rpyxyz\": [0, 0"; break;
          case KinematicsMode::kSilent: break;
        }
      } else {
        violations.push_back("unknown message type: " + type);
        reply = ErrorFrame("unknown message type " + type, ref);
      }
    }
    if (!reply.empty()) Reply(hdl, reply);
  }
};

FakeDigit::FakeDigit() : impl_(std::make_unique<Impl>()) {
  Impl* self = impl_.get();
  Server& s = self->server;
  s.clear_access_channels(websocketpp::log::alevel::all);
  s.clear_error_channels(websocketpp::log::elevel::all);
  s.init_asio();
  s.set_reuse_addr(true);
  s.set_validate_handler([self](Hdl hdl) {
    auto con = self->server.get_con_from_hdl(hdl);
    const auto& offered = con->get_requested_subprotocols();
    std::lock_guard<std::mutex> lock(self->mu);
    if (std::find(offered.begin(), offered.end(), kSubprotocol) == offered.end()) {
      self->saw_subprotocol = false;
      self->violations.push_back("client did not offer subprotocol json-v1-agility");
      return false;
    }
    if (self->select_subprotocol) con->select_subprotocol(kSubprotocol);
    return true;
  });
  s.set_open_handler([self](Hdl hdl) {
    bool close_now = false;
    {
      std::lock_guard<std::mutex> lock(self->mu);
      self->privileged[hdl] = false;
      ++self->connections;
      close_now = self->close_on_open;
    }
    if (close_now) {
      websocketpp::lib::error_code ec;
      self->server.close(hdl, websocketpp::close::status::going_away, "robot shutting down", ec);
    }
  });
  auto gone = [self](Hdl hdl) {
    std::lock_guard<std::mutex> lock(self->mu);
    self->privileged.erase(hdl);
  };
  s.set_close_handler(gone);
  s.set_fail_handler(gone);
  s.set_message_handler([self](Hdl hdl, Server::message_ptr msg) { self->OnMessage(hdl, msg->get_payload()); });
  s.listen(asio::ip::tcp::endpoint(asio::ip::make_address("127.0.0.1"), 0));
  websocketpp::lib::error_code ec;
  self->port = s.get_local_endpoint(ec).port();
  s.start_accept();
  s.start_perpetual();
  self->io = std::thread([self] { self->server.run(); });
}

FakeDigit::~FakeDigit() {
  impl_->server.stop_perpetual();
  impl_->server.stop();
  if (impl_->io.joinable()) impl_->io.join();
}

std::uint16_t FakeDigit::port() const { return impl_->port; }

void FakeDigit::SetPrivilegeMode(PrivilegeMode mode) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->privilege_mode = mode;
}
void FakeDigit::SetKinematicsMode(KinematicsMode mode) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->kinematics_mode = mode;
}
void FakeDigit::SetReplyDelay(std::chrono::milliseconds delay) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->delay = delay;
}
void FakeDigit::SetSelectSubprotocol(bool select) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->select_subprotocol = select;
}
void FakeDigit::SetRefuseMoves(bool refuse) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->refuse_moves = refuse;
}
void FakeDigit::SetCloseOnOpen(bool close) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->close_on_open = close;
}
void FakeDigit::SetPose(const Pose2D& pose) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->Integrate(Clock::now());
  impl_->pose = pose;
}
void FakeDigit::SetTimeScale(double scale) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->Integrate(Clock::now());
  impl_->time_scale = scale;
}

void FakeDigit::DropConnections() {
  Impl* self = impl_.get();
  asio::post(self->server.get_io_service(), [self] {
    std::vector<Hdl> open;
    {
      std::lock_guard<std::mutex> lock(self->mu);
      for (const auto& [hdl, has] : self->privileged) open.push_back(hdl);
    }
    for (const auto& hdl : open) {
      websocketpp::lib::error_code ec;
      auto con = self->server.get_con_from_hdl(hdl, ec);
      if (!ec && con) con->terminate(websocketpp::lib::error_code());
    }
  });
}

void FakeDigit::StopListening() {
  Impl* self = impl_.get();
  asio::post(self->server.get_io_service(), [self] {
    websocketpp::lib::error_code ec;
    self->server.stop_listening(ec);
  });
}

void FakeDigit::SendRaw(const std::string& frame) {
  Impl* self = impl_.get();
  asio::post(self->server.get_io_service(), [self, frame] {
    std::vector<Hdl> open;
    {
      std::lock_guard<std::mutex> lock(self->mu);
      for (const auto& [hdl, has] : self->privileged) open.push_back(hdl);
    }
    for (const auto& hdl : open) {
      websocketpp::lib::error_code ec;
      self->server.send(hdl, frame, websocketpp::frame::opcode::text, ec);
    }
  });
}

Pose2D FakeDigit::TruePose() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  impl_->Integrate(Clock::now());
  return impl_->pose;
}
std::vector<FakeDigit::Move> FakeDigit::Moves() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->moves;
}
int FakeDigit::Connections() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->connections;
}
int FakeDigit::PrivilegeRequests() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->privilege_requests;
}
int FakeDigit::KinematicsQueries() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->kinematics_queries;
}
std::vector<std::string> FakeDigit::ReceivedTypes() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->received_types;
}
bool FakeDigit::SawSubprotocol() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->saw_subprotocol;
}
std::vector<std::string> FakeDigit::Violations() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->violations;
}

}  // namespace bipednav::sim::digit_test
