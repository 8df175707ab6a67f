#include "src/cli/interrupt.h"

#include <unistd.h>

#include <csignal>
#include <cstring>

#include "src/common/atomic_file.h"

namespace adrc::cli {

namespace {

volatile bool g_interrupted = false;
volatile std::sig_atomic_t g_signal = 0;
volatile std::sig_atomic_t g_poll = 0;      // 1: the first signal only sets g_interrupted
const char* volatile g_end_note = nullptr;  // EndAtOnceOnSignal's line, if set

void Say(const char* text, std::size_t size) { (void)!write(2, text, size); }

extern "C" void AdrcOnSignal(int sig) {
  if (!g_poll || g_interrupted) {
    RemoveOpenTemporaryFiles();
    static const char kEnd[] = "\nadrc: stopped by a signal (its temporary files removed)\n";
    const char* note = g_end_note;
    if (note != nullptr) {
      Say(note, std::strlen(note));
    } else {
      Say(kEnd, sizeof(kEnd) - 1);
    }
    _exit(128 + sig);
  }
  g_signal = sig;
  g_interrupted = true;
  static const char kStop[] =
      "\ninterrupted: finishing the current step and writing results (signal again to abort)\n";
  Say(kStop, sizeof(kStop) - 1);
}

void Install() {
  struct sigaction sa {};
  sa.sa_handler = AdrcOnSignal;
  sigemptyset(&sa.sa_mask);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) sigaddset(&sa.sa_mask, sig);
  for (const int sig : {SIGINT, SIGTERM, SIGHUP}) {
    // nohup's "ignore SIGHUP" stays. (SIGINT is handled even when inherited as ignored, as
    // in the background jobs of a non-interactive shell: `kill -INT` stops such a job.)
    struct sigaction old {};
    if (sig == SIGHUP && sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
    sigaction(sig, &sa, nullptr);
  }
}

}  // namespace

void InstallTerminationCleanup() { Install(); }

const volatile bool* InstallInterruptHandler() {
  g_poll = 1;
  Install();
  return &g_interrupted;
}

void EndAtOnceOnSignal(const char* note) {
  g_end_note = note;
  g_poll = 0;
}

int InterruptExitCode() { return g_signal != 0 ? 128 + g_signal : 130; }

}  // namespace adrc::cli
