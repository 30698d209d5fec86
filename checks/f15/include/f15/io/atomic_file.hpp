#pragma once
// Output files appear whole or not at all: written under a temporary name in the same folder,
// every write, the fsync and the close checked, then renamed over the target (rename is atomic
// within a file system) and the folder synced, so that nothing is reported written that is not
// on disk. Errors are std::runtime_error "PATH: what failed: strerror".
#include <filesystem>
#include <string>
#include <vector>

namespace f15::io {

void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// Several files that belong together: all temporaries are written first, then renamed; if any
// write fails, none of the targets is touched and the temporaries are removed.
void write_files_atomically(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// One file written in place (inside a staging folder that is itself renamed when complete, see
// output_folder.hpp): every write and the close checked, no fsync (the folder's commit syncs).
void write_file_checked(const std::filesystem::path& path, const std::string& content);
void write_files_checked(const std::vector<std::pair<std::filesystem::path, std::string>>& files);

// fsync of a file or folder by path (a folder after a rename in it, so the rename is durable).
void sync_path(const std::filesystem::path& path);

// rename(2) with its error reported: "cannot rename FROM to TO: strerror".
void rename_checked(const std::filesystem::path& from, const std::filesystem::path& to);

}  // namespace f15::io
