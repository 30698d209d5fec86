#include "progress.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <sys/time.h>
#include <unistd.h>

namespace f15::cli {
namespace {

constexpr int kEverySeconds = 10;
const char* g_prefix = "";
volatile std::sig_atomic_t g_ticks = 0;

// Only write(2) and integer formatting: safe in a handler.
void on_alarm(int) {
    const int saved = errno;
    g_ticks = g_ticks + 1;
    char line[160];
    std::size_t n = 0;
    for (const char* p = g_prefix; *p && n < 100; ++p) line[n++] = *p;
    const char* mid = ": still computing (";
    for (const char* p = mid; *p; ++p) line[n++] = *p;
    char digits[16];
    int d = 0;
    for (long s = long(g_ticks) * kEverySeconds; s > 0 || d == 0; s /= 10) digits[d++] = char('0' + s % 10);
    while (d > 0) line[n++] = digits[--d];
    for (const char* p = " s)\n"; *p; ++p) line[n++] = *p;
    [[maybe_unused]] const ssize_t w = ::write(STDERR_FILENO, line, n);
    errno = saved;
}

void set_timer(int seconds) {
    itimerval t{};
    t.it_value.tv_sec = seconds;
    t.it_interval.tv_sec = seconds;
    ::setitimer(ITIMER_REAL, &t, nullptr);
}

}  // namespace

Heartbeat::Heartbeat(const char* prefix, bool enabled) : enabled_(enabled) {
    if (!enabled_) return;
    g_prefix = prefix;
    g_ticks = 0;
    struct sigaction sa {};
    sa.sa_handler = on_alarm;
    sa.sa_flags = SA_RESTART;  // system calls resume after a tick
    sigemptyset(&sa.sa_mask);
    ::sigaction(SIGALRM, &sa, nullptr);
    set_timer(kEverySeconds);
}

Heartbeat::~Heartbeat() {
    if (enabled_) set_timer(0);
}

}  // namespace f15::cli
