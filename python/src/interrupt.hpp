#pragma once
// Ctrl-C during a call that runs with the GIL released. Python's SIGINT handler only sets a flag that the
// interpreter reads between bytecodes, which a long simulate() never reaches, so Ctrl-C would wait for the
// run's end. The first watch on the main thread (the only one Python delivers signals to) puts a handler in
// front of Python's that sets an atomic flag and then calls Python's handler, and leaves it there (outside
// a call it changes nothing: Python's handler still runs). During a call, the simulator polls the flag
// (RunOptions::cancel, every 256 steps) and stops, and after it raise_if_interrupted() lets Python's handler
// act (the default one raises KeyboardInterrupt).
#include <atomic>

namespace blocksim::python {

class SigintWatch {
 public:
  // With the GIL held. Watches only on the main thread, and only when Python handles SIGINT itself (not
  // when it is ignored or left to its default); watches nest (the outermost one clears the flag).
  SigintWatch();
  ~SigintWatch();
  SigintWatch(const SigintWatch&) = delete;
  SigintWatch& operator=(const SigintWatch&) = delete;

  // The flag to poll (RunOptions::cancel, TuneArgs::stop), or null when not watching.
  const std::atomic<bool>* flag() const;
  bool fired() const;
  // With the GIL held: after a SIGINT, runs Python's signal handlers now; throws error_already_set with
  // what they raised (KeyboardInterrupt). Returns when they raised nothing.
  void raise_if_interrupted() const;

 private:
  bool active_ = false;
};

// Called once at import, on the thread that imports the module (normally the main thread).
void remember_main_thread();

}  // namespace blocksim::python
