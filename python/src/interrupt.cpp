#include "python/src/interrupt.hpp"

#include <pybind11/pybind11.h>

#include <csignal>

namespace py = pybind11;

namespace blocksim::python {

namespace {

std::atomic<bool> g_fired{false};
struct sigaction g_python_handler {};
// Touched only on the main thread with the GIL held:
int g_depth = 0;  // watches open
unsigned long g_main_thread = 0;

// Async-signal-safe: a lock-free atomic store, then Python's own handler (itself async-signal-safe).
extern "C" void on_sigint(int sig, siginfo_t* info, void* context) {
  g_fired.store(true, std::memory_order_relaxed);
  if (g_python_handler.sa_flags & SA_SIGINFO)
    g_python_handler.sa_sigaction(sig, info, context);
  else if (g_python_handler.sa_handler != SIG_DFL && g_python_handler.sa_handler != SIG_IGN)
    g_python_handler.sa_handler(sig);
}

bool is_mine(const struct sigaction& a) {
  return (a.sa_flags & SA_SIGINFO) && a.sa_sigaction == on_sigint;
}

bool python_handles_sigint(const struct sigaction& a) {
  if (a.sa_flags & SA_SIGINFO) return a.sa_sigaction != nullptr;
  return a.sa_handler != SIG_DFL && a.sa_handler != SIG_IGN;
}

// Once installed, on_sigint stays: installing and restoring it around every call cost two system calls
// (together about 4 us on this VM, a tenth of a small diagram's whole call). Python replaces it whenever
// the program calls signal.signal(SIGINT, ...), so every watch looks (one system call) and puts it back in
// front of Python's handler if Python handles SIGINT.
bool chained() {
  struct sigaction current {};
  if (sigaction(SIGINT, nullptr, &current) != 0) return false;
  if (is_mine(current)) return true;
  if (!python_handles_sigint(current)) return false;  // ignored, or the default: left alone
  g_python_handler = current;                         // on_sigint is not installed: it cannot be running
  struct sigaction mine {};
  mine.sa_sigaction = on_sigint;
  mine.sa_mask = current.sa_mask;
  mine.sa_flags = SA_SIGINFO | (current.sa_flags & (SA_ONSTACK | SA_RESTART));
  return sigaction(SIGINT, &mine, nullptr) == 0;
}

}  // namespace

void remember_main_thread() {
  g_main_thread = py::module_::import("threading").attr("main_thread")().attr("ident").cast<unsigned long>();
}

SigintWatch::SigintWatch() {
  if (PyThread_get_thread_ident() != g_main_thread) return;
  if (g_depth == 0) {
    if (!chained()) return;
    g_fired.store(false);
    // A SIGINT that came between the caller's last bytecode and the line above tripped Python's handler only
    // (the flag it also set is now cleared): the run would never see it and would go to its end. Python's
    // handlers run now instead, so such a Ctrl-C interrupts the call before it starts; one that comes after
    // the line above sets the flag the run polls.
    if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  ++g_depth, active_ = true;
}

SigintWatch::~SigintWatch() {
  if (active_) --g_depth;
}

const std::atomic<bool>* SigintWatch::flag() const {
  return active_ ? &g_fired : nullptr;
}

bool SigintWatch::fired() const {
  return active_ && g_fired.load(std::memory_order_relaxed);
}

void SigintWatch::raise_if_interrupted() const {
  if (fired() && PyErr_CheckSignals() != 0) throw py::error_already_set();
}

}  // namespace blocksim::python
