#include "f15/io/interrupt_cleanup.hpp"

#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <stdexcept>
#include <sys/syscall.h>
#include <unistd.h>

namespace f15::io {
namespace {

char g_dir[4096];
volatile std::sig_atomic_t g_armed = 0;

// The record getdents64 fills (linux_dirent64; glibc declares no type for it).
struct DirEntry64 {
    unsigned long long ino;
    long long off;
    unsigned short reclen;
    unsigned char type;
    char name[1];
};

// Removes `name` (relative to the folder `at`) and, for a folder, all it holds; depth-limited,
// symbolic links removed as links, never followed. Only system calls: safe in a handler.
void remove_tree_at(int at, const char* name, int depth) {
    if (::unlinkat(at, name, 0) == 0 || (errno != EISDIR && errno != EPERM) || depth > 64) return;
    const int fd = ::openat(at, name, O_RDONLY | O_DIRECTORY | O_NOFOLLOW | O_CLOEXEC);
    if (fd < 0) return;
    alignas(8) char buf[2048];
    for (bool removed = true; removed;) {  // entries removed while listing: list again until none is left
        removed = false;
        ::lseek(fd, 0, SEEK_SET);
        for (long n; (n = ::syscall(SYS_getdents64, fd, buf, sizeof buf)) > 0;) {
            for (long off = 0; off < n;) {
                const auto* e = reinterpret_cast<const DirEntry64*>(buf + off);
                off += e->reclen;
                if (std::strcmp(e->name, ".") == 0 || std::strcmp(e->name, "..") == 0) continue;
                remove_tree_at(fd, e->name, depth + 1);
                removed = true;
            }
        }
    }
    ::close(fd);
    ::unlinkat(at, name, AT_REMOVEDIR);
}

void on_interrupt(int sig) {
    if (g_armed) remove_tree_at(AT_FDCWD, g_dir, 0);
    // SA_RESETHAND has restored the default action: raised again, it ends the process as the
    // signal would have (the signal is blocked in the handler and delivered when it returns).
    ::raise(sig);
}

void install_once() {
    static const bool installed = [] {
        struct sigaction sa {};
        sa.sa_handler = on_interrupt;
        sa.sa_flags = SA_RESETHAND;
        sigemptyset(&sa.sa_mask);
        for (int sig : {SIGINT, SIGTERM}) {
            struct sigaction old {};
            // A signal the caller chose to ignore (nohup, a shell's background job) stays ignored.
            if (::sigaction(sig, nullptr, &old) == 0 && old.sa_handler == SIG_IGN) continue;
            ::sigaction(sig, &sa, nullptr);
        }
        return true;
    }();
    (void)installed;
}

sigset_t interrupt_set() {
    sigset_t s;
    sigemptyset(&s);
    sigaddset(&s, SIGINT);
    sigaddset(&s, SIGTERM);
    return s;
}

}  // namespace

void remove_on_interrupt(const std::filesystem::path& dir) {
    const std::string s = dir.string();
    if (s.size() + 1 > sizeof g_dir) throw std::runtime_error(s + ": path too long");
    install_once();
    InterruptsHeld hold;  // the handler never sees a half-copied path
    std::memcpy(g_dir, s.c_str(), s.size() + 1);
    g_armed = 1;
}

void forget_on_interrupt() { g_armed = 0; }

void remove_armed_folder_now() {
    InterruptsHeld hold;
    if (g_armed) remove_tree_at(AT_FDCWD, g_dir, 0);
    g_armed = 0;
}

InterruptsHeld::InterruptsHeld() {
    const sigset_t s = interrupt_set();
    ::sigprocmask(SIG_BLOCK, &s, &old_);
}
InterruptsHeld::~InterruptsHeld() { ::sigprocmask(SIG_SETMASK, &old_, nullptr); }

}  // namespace f15::io
