// SPDX-License-Identifier: BSD-3-Clause
// Stopping long work from another thread: the mesh readers and the BVH build ask a CancelToken
// every so often whether to stop, and throw Cancelled when it says so.
#pragma once

#include <atomic>
#include <stdexcept>

namespace sketch {

/// Thrown by work that stopped because its CancelToken asked it to. Not an error in the input:
/// callers tell it apart from MeshFileError and the like and show nothing.
class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

/// A request to stop, set by one thread (cancel()) and polled by the work (requested()).
/// Thread-safe; the parallel BVH build polls it from several threads at once.
class CancelToken {
 public:
  CancelToken() = default;
  CancelToken(const CancelToken&) = delete;
  CancelToken& operator=(const CancelToken&) = delete;
  virtual ~CancelToken() = default;

  void cancel() { requested_.store(true, std::memory_order_relaxed); }
  /// Whether the work should stop. Tests override it to stop after a given number of polls.
  virtual bool requested() const { return requested_.load(std::memory_order_relaxed); }

 private:
  std::atomic<bool> requested_{false};
};

/// Throws Cancelled when `token` (may be null: never cancelled) asks to stop.
inline void throw_if_cancelled(const CancelToken* token) {
  if (token && token->requested()) throw Cancelled();
}

/// For loops over many small items: asks the token once every 2^16 calls of tick(), so that
/// polling costs nothing next to the work (64k PLY faces or OBJ lines take about a millisecond).
class CancelPoll {
 public:
  explicit CancelPoll(const CancelToken* token) : token_(token) {}
  void tick() {
    if (token_ && (++count_ & 0xffff) == 0) throw_if_cancelled(token_);
  }
  void now() const { throw_if_cancelled(token_); }

 private:
  const CancelToken* token_;
  unsigned count_ = 0;
};

}  // namespace sketch
