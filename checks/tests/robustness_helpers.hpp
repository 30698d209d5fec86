#pragma once
// Helpers of the robustness tests (label `robustness`): files, folders and the tool's exit status.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <sys/wait.h>

namespace robustness {

namespace fs = std::filesystem;

inline std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

inline void write(const fs::path& p, const std::string& content) { std::ofstream(p, std::ios::binary | std::ios::trunc) << content; }

// Every file and folder under `dir` with its bytes ("" for a folder), to assert that nothing was
// written, touched or left behind.
inline std::map<std::string, std::string> snapshot(const fs::path& dir) {
    std::map<std::string, std::string> m;
    for (const auto& e : fs::recursive_directory_iterator(dir))
        m[fs::relative(e.path(), dir).string()] = e.is_regular_file() ? slurp(e.path()) : std::string();
    return m;
}

// The exit status of a shell command (-1 when a signal ended it).
inline int shell_status(const std::string& cmd) {
    const int rc = std::system(cmd.c_str());
    return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

// One line on stderr (what the README promises): the message and its newline.
inline bool one_line(const std::string& err) { return !err.empty() && err.find('\n') == err.size() - 1; }

// A fresh folder for one test, removed by the caller.
inline fs::path scratch(const std::string& tag) {
    const fs::path d = fs::temp_directory_path() / ("f15check_" + tag + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

}  // namespace robustness
