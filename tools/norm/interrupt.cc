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
  for (int i = 0; i < 3; ++i)
    if (g_old[i].sa_handler != SIG_IGN) sigaction(kSignals[i], &dfl, nullptr);
}

}  // namespace

Interrupts::Interrupts() {
  g_raised.store(false);
  g_signal = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sa.sa_flags = SA_RESTART;  // the other threads' reads and writes go on
  sigemptyset(&sa.sa_mask);
  for (int i = 0; i < 3; ++i) {
    sigaction(kSignals[i], nullptr, &g_old[i]);
    // an ignored signal stays ignored: `nohup norm experiment` must survive
    // the hang-up, and a background job of a script its SIGINT
    if (g_old[i].sa_handler != SIG_IGN) sigaction(kSignals[i], &sa, nullptr);
  }
}

Interrupts::~Interrupts() {
  for (int i = 0; i < 3; ++i) sigaction(kSignals[i], &g_old[i], nullptr);
}

const std::atomic<bool>& Interrupts::flag() const { return g_raised; }
int Interrupts::signal() const { return g_signal; }

}  // namespace norm::cli
