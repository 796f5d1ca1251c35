// SIGINT, SIGTERM and SIGHUP during a sweep: the first one asks the sweep
// to stop (no run starts, those running stop at their next control cycle,
// the finished records stay); a second one ends the process as usual.
#pragma once

#include <atomic>

namespace norm::cli {

class Interrupts {
 public:
  // Installs the handlers until the object goes away (one at a time).
  Interrupts();
  ~Interrupts();
  Interrupts(const Interrupts&) = delete;
  Interrupts& operator=(const Interrupts&) = delete;

  const std::atomic<bool>& flag() const;
  bool raised() const { return flag().load(); }
  int signal() const;  // the signal that asked (0: none)
};

}  // namespace norm::cli
