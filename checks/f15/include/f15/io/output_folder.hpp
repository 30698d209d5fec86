#pragma once
// The folder given as --out to `run`, `simulate` and `report`. A folder is the tool's only where
// the tool made it: the marker file (kOutputMarker: the kind of run and every file and folder written)
// says so. The outputs are written into a staging folder beside the target, ".NAME.tmp-PID", and
// moved into place only when complete and on disk, so that
//   - a non-empty folder without the marker is refused before any computing, never deleted, and
//     a marked folder that holds anything the marker does not list is refused too;
//   - a marked folder is replaced whole (whatever kind of run wrote it), never mixed;
//   - a failed or interrupted run leaves the target as it was and no empty folder behind;
//     SIGINT and SIGTERM remove the staging folder (interrupt_cleanup.hpp), and staging folders
//     of processes no longer alive (SIGKILL) are cleared at the next start for the same target;
//   - "DIR/", "." and ".." are the folders they name.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace f15::io {

inline constexpr const char* kOutputMarker = ".f15check-output.json";
inline constexpr const char* kOutputMarkerSchema = "f15check-output/1";

// A target the tool may not write: what() is one line "DIR: why (what to do)" (exit 2).
struct OutputFolderError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// The folder `p` names, absolute, without a trailing slash, "." or "..".
std::filesystem::path normalized_folder(const std::filesystem::path& p);

class OutputFolder {
public:
    // Checks `target` (OutputFolderError when refused), clears stale staging folders of dead
    // processes and makes this process's staging folder. `kind` goes into the marker
    // ("equilibrium", "periodic", "two_parameter", "simulation", "report").
    OutputFolder(const std::filesystem::path& target, std::string kind);
    ~OutputFolder();  // removes the staging folder (and any parent it made) unless committed
    OutputFolder(const OutputFolder&) = delete;
    OutputFolder& operator=(const OutputFolder&) = delete;

    const std::filesystem::path& target() const { return target_; }
    const std::filesystem::path& staging() const { return staging_; }
    // The kind of run whose outputs the target holds now ("" for a new or empty folder).
    const std::string& previous_kind() const { return previous_kind_; }
    // An extra field of the marker (e.g. "outside_physical_range": true).
    void mark(const std::string& key, const nlohmann::json& value) { extra_[key] = value; }

    // Writes the marker, syncs every file of the staging folder to disk and moves its entries
    // into the target in place of the old ones (SIGINT and SIGTERM held back meanwhile).
    void commit();

private:
    std::filesystem::path target_, staging_, made_parent_;
    std::string kind_, previous_kind_;
    nlohmann::json extra_ = nlohmann::json::object();
    bool committed_ = false;
};

}  // namespace f15::io
