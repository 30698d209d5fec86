#pragma once
// Progress of a long computation on stderr: "f15check run: still computing (30 s)" every 10 s
// from a SIGALRM timer, so the numerics need no hook (and stay single-threaded). Off with --quiet.
#include <ostream>

namespace f15::cli {

// Where the progress and summary lines go: `err`, or nowhere with --quiet.
inline std::ostream& progress_stream(bool quiet, std::ostream& err) {
    static std::ostream none(nullptr);
    return quiet ? none : err;
}

class Heartbeat {
public:
    // `prefix` ("f15check run") must outlive the object; nothing happens when `enabled` is false.
    Heartbeat(const char* prefix, bool enabled);
    ~Heartbeat();
    Heartbeat(const Heartbeat&) = delete;
    Heartbeat& operator=(const Heartbeat&) = delete;

private:
    bool enabled_;
};

}  // namespace f15::cli
