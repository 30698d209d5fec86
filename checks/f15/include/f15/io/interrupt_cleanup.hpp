#pragma once
// A staging folder removed when the process is stopped by SIGINT or SIGTERM (the signal then
// takes its default effect, so the exit status still says which). SIGKILL cannot be caught: what
// it leaves is cleared at the next start (output_folder.hpp). One folder at a time; the removal
// in the handler uses only async-signal-safe system calls.
#include <csignal>
#include <filesystem>

namespace f15::io {

// Installs the handlers (once) and arms them for `dir` (absolute), replacing any earlier folder.
void remove_on_interrupt(const std::filesystem::path& dir);
// Disarms them: the folder is the caller's again (committed or removed).
void forget_on_interrupt();
// Removes the armed folder at once, for a process that ends without unwinding its stack
// (std::terminate, e.g. std::bad_alloc thrown through a noexcept function).
void remove_armed_folder_now();

// SIGINT and SIGTERM held back while a folder is moved into place, so that an interrupt never
// stops the moves half-way (it takes effect when the guard ends).
class InterruptsHeld {
public:
    InterruptsHeld();
    ~InterruptsHeld();
    InterruptsHeld(const InterruptsHeld&) = delete;
    InterruptsHeld& operator=(const InterruptsHeld&) = delete;

private:
    sigset_t old_;  // restored as it was, so that guards may nest
};

}  // namespace f15::io
