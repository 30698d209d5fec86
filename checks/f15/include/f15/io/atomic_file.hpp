#pragma once
// Output files appear whole or not at all: written under a temporary name in the same folder,
// flushed, then renamed over the target (rename is atomic within a file system).
#include <filesystem>
#include <string>
#include <vector>

namespace f15::io {

void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// Several files that belong together: all temporaries are written first, then renamed; if any
// write fails, none of the targets is touched and the temporaries are removed.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

}  // namespace f15::io
