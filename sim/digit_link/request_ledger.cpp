#include "sim/digit_link/request_ledger.hpp"

namespace bipednav::sim {

const char* ToString(RequestKind kind) {
  switch (kind) {
    case RequestKind::kPrivilege: return "request-privilege";
    case RequestKind::kMotion: return "action-move";
    case RequestKind::kKinematics: return "get-object-kinematics";
    case RequestKind::kUnknown: break;
  }
  return "";
}

bool IsEssential(RequestKind kind) { return kind == RequestKind::kPrivilege || kind == RequestKind::kMotion; }

RequestLedger::RequestLedger(std::size_t capacity) : ring_(capacity == 0 ? 1 : capacity) {}

std::int64_t RequestLedger::Issue(RequestKind kind) {
  const std::int64_t ref = next_++;
  ring_[static_cast<std::size_t>(ref) % ring_.size()] = Entry{ref, kind};
  return ref;
}

RequestKind RequestLedger::Lookup(std::int64_t ref) const {
  if (ref <= 0) return RequestKind::kUnknown;
  const Entry& e = ring_[static_cast<std::size_t>(ref) % ring_.size()];
  return e.ref == ref ? e.kind : RequestKind::kUnknown;
}

}  // namespace bipednav::sim
