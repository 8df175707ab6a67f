#include "src/cli/interrupt.h"

#include <unistd.h>

#include <csignal>

namespace adrc::cli {

namespace {

volatile bool g_interrupted = false;

extern "C" void AdrcOnInterrupt(int) {
  if (g_interrupted) _exit(130);
  g_interrupted = true;
  static const char kMessage[] =
      "\ninterrupted: finishing the current step and writing results (Ctrl-C again to abort)\n";
  (void)!write(2, kMessage, sizeof(kMessage) - 1);
}

}  // namespace

const volatile bool* InstallInterruptHandler() {
  struct sigaction sa {};
  sa.sa_handler = AdrcOnInterrupt;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  return &g_interrupted;
}

}  // namespace adrc::cli
