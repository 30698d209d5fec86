#include "f15/io/atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <unistd.h>

namespace f15::io {
namespace fs = std::filesystem;

namespace {
fs::path temporary_for(const fs::path& path) {
    return path.parent_path() / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()));
}
void write_temporary(const fs::path& tmp, const std::string& content) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(tmp.parent_path().string() + ": cannot write (does the folder exist and is it writable?)");
    out << content;
    out.flush();
    if (!out) throw std::runtime_error(tmp.string() + ": write failed");
}
}  // namespace

void write_file_atomically(const fs::path& path, const std::string& content) {
    write_files_atomically({{path, content}});
}

void write_files_atomically(const std::vector<std::pair<fs::path, std::string>>& files) {
    std::vector<fs::path> temps;
    try {
        for (const auto& [path, content] : files) {
            temps.push_back(temporary_for(path));
            write_temporary(temps.back(), content);
        }
    } catch (...) {
        std::error_code ec;
        for (const auto& t : temps) fs::remove(t, ec);
        throw;
    }
    for (std::size_t i = 0; i < files.size(); ++i) fs::rename(temps[i], files[i].first);
}

}  // namespace f15::io
