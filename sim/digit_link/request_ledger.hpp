// Which request a reply or an error answers. Every request DigitLink sends carries a reference
// number (the optional third element of Agility's `[type, {fields}, ref]` messages); the ledger
// hands out increasing numbers and remembers the kind of the last `capacity` requests, so an
// `error` can be attributed: an error about the privilege request or a motion command ends the
// session, an error about an optional request (the kinematics query) is a warning, and an error
// that names no request of ours (or one too old to remember) is a warning too.
// Not thread-safe: the owner locks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace bipednav::sim {

enum class RequestKind { kUnknown, kPrivilege, kMotion, kKinematics };

/// The message type of the request ("request-privilege", "action-move", "get-object-kinematics";
/// "" for kUnknown).
const char* ToString(RequestKind kind);

/// True for requests whose refusal ends the session (privilege, motion).
bool IsEssential(RequestKind kind);

class RequestLedger {
 public:
  explicit RequestLedger(std::size_t capacity = 1024);

  /// A fresh reference number for a request of this kind.
  std::int64_t Issue(RequestKind kind);
  /// The kind of the request with this reference number if it is one of the last `capacity`,
  /// else kUnknown.
  RequestKind Lookup(std::int64_t ref) const;

 private:
  struct Entry {
    std::int64_t ref = 0;  // 0: empty
    RequestKind kind = RequestKind::kUnknown;
  };
  std::vector<Entry> ring_;
  std::int64_t next_ = 1;
};

}  // namespace bipednav::sim
