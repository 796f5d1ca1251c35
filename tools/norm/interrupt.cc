#include "tools/norm/interrupt.h"

#include <signal.h>

namespace norm::cli {
namespace {

std::atomic<bool> g_raised{false};
volatile sig_atomic_t g_signal = 0;
constexpr int kSignals[] = {SIGINT, SIGTERM, SIGHUP};
struct sigaction g_old[3];

extern "C" void on_signal(int sig) {
  g_signal = sig;
  g_raised.store(true);
  // a second signal takes the default action: the process ends at once
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  for (int s : kSignals) sigaction(s, &dfl, nullptr);
}

}  // namespace

Interrupts::Interrupts() {
  g_raised.store(false);
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &sa, &g_old[i]);
}

Interrupts::~Interrupts() {
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &g_old[i], nullptr);
}

const std::atomic<bool>& Interrupts::flag() const { return g_raised; }
int Interrupts::signal() const { return g_signal; }

}  // namespace norm::cli
