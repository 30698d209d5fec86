#include "f15/io/output_folder.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "f15/io/atomic_file.hpp"
#include "f15/io/interrupt_cleanup.hpp"

namespace f15::io {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string reason(const std::error_code& ec) { return ec.message(); }

std::vector<std::string> entries_of(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::directory_iterator(dir)) names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
}

// Every file and folder under `dir`, relative ("runs/spin_elevator/branch.json"), sorted.
std::vector<std::string> tree_of(const fs::path& dir) {
    std::vector<std::string> names;
    for (const auto& e : fs::recursive_directory_iterator(dir)) names.push_back(fs::relative(e.path(), dir).string());
    std::sort(names.begin(), names.end());
    return names;
}

// The marker of a folder: its kind and entries; OutputFolderError when unreadable.
json read_marker(const fs::path& dir) {
    std::ifstream in(dir / kOutputMarker);
    std::stringstream s;
    s << in.rdbuf();
    try {
        json m = json::parse(s.str());
        if (m.value("schema", "") == kOutputMarkerSchema && m.contains("kind") && m["kind"].is_string() &&
            m.contains("entries") && m["entries"].is_array())
            return m;
    } catch (const json::exception&) {
    }
    throw OutputFolderError(dir.string() + ": its " + kOutputMarker + " is not f15check's; the folder is not replaced "
                            "(remove it by hand or choose another --out)");
}

// Staging ("." + NAME + ".tmp-PID"), set-aside (".old-PID") and the report's earlier
// ("NAME.tmp-PID") folders of this target: the PID, or 0 for another name.
long owner_pid(const std::string& entry, const std::string& name) {
    for (const std::string& prefix : {"." + name + ".tmp-", "." + name + ".old-", name + ".tmp-", name + ".old-"}) {
        if (entry.size() <= prefix.size() || entry.compare(0, prefix.size(), prefix) != 0) continue;
        const std::string digits = entry.substr(prefix.size());
        if (digits.find_first_not_of("0123456789") != std::string::npos || digits.size() > 9) return 0;
        return std::stol(digits);
    }
    return 0;
}

// Folders left by a process that is no longer alive (killed by SIGKILL, a power cut).
void clear_stale(const fs::path& parent, const std::string& name) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(parent, ec)) {
        const long pid = owner_pid(e.path().filename().string(), name);
        if (pid <= 0 || pid == ::getpid() || !e.is_directory(ec)) continue;
        if (::kill(static_cast<pid_t>(pid), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to know
        // An unhidden NAME.tmp-PID may be a user's folder: only one laid out as the report's
        // earlier staging folders were (figures/ and runs/) is taken for the tool's.
        const bool hidden = e.path().filename().string().front() == '.';
        if (!hidden && !(fs::is_directory(e.path() / "figures", ec) && fs::is_directory(e.path() / "runs", ec))) continue;
        fs::remove_all(e.path(), ec);
    }
}

// ".NAME.tmp-PID" or ".NAME.old-PID" beside the target (appended piecewise: GCC 12 reports a
// -Wrestrict false positive for the one-expression form).
fs::path sibling(const fs::path& target, const char* tag) {
    std::string name = ".";
    name += target.filename().string();
    name += tag;
    name += std::to_string(::getpid());
    return target.parent_path() / name;
}

void sync_tree(const fs::path& dir) {
    for (const auto& e : fs::recursive_directory_iterator(dir))
        if (e.is_regular_file() || e.is_directory()) sync_path(e.path());
    sync_path(dir);
}

// Renames done so far, undone in reverse when a later one fails.
class Moves {
public:
    void move(const fs::path& from, const fs::path& to) {
        rename_checked(from, to);
        done_.emplace_back(from, to);
    }
    void undo() noexcept {
        for (auto it = done_.rbegin(); it != done_.rend(); ++it) std::rename(it->second.c_str(), it->first.c_str());
    }

private:
    std::vector<std::pair<fs::path, fs::path>> done_;
};

// The kind of run a folder holds ("" when new or empty); OutputFolderError when it is not the
// tool's to replace.
std::string replaceable_kind(const fs::path& target) {
    std::error_code ec;
    const auto st = fs::symlink_status(target, ec);
    if (fs::exists(st)) {
        if (!fs::is_directory(st))
            throw OutputFolderError(target.string() + ": exists and is not a folder; nothing is written (choose another --out)");
        const auto names = entries_of(target);
        if (!names.empty()) {
            if (std::find(names.begin(), names.end(), kOutputMarker) == names.end())
                throw OutputFolderError(target.string() + ": the folder is not empty and was not written by f15check (no " +
                                        kOutputMarker + "); nothing in it is deleted (choose a new or empty folder for --out)");
            const json marker = read_marker(target);
            const auto& listed = marker["entries"];
            for (const auto& n : tree_of(target)) {
                if (n == kOutputMarker) continue;
                if (std::find(listed.begin(), listed.end(), json(n)) == listed.end())
                    throw OutputFolderError(target.string() + ": holds '" + n + "', which f15check did not write; the folder is "
                                            "not replaced (move the file away or choose another --out)");
            }
            return marker["kind"].get<std::string>();
        }
    }
    return {};
}

}  // namespace

fs::path normalized_folder(const fs::path& p) {
    if (p.empty()) throw OutputFolderError("--out: an empty folder name");
    std::error_code ec;
    fs::path a = fs::weakly_canonical(fs::absolute(p), ec);
    if (ec) a = fs::absolute(p).lexically_normal();
    while (!a.has_filename() && a != a.root_path()) a = a.parent_path();
    if (a == a.root_path()) throw OutputFolderError(p.string() + ": the root folder cannot be an output folder");
    return a;
}

OutputFolder::OutputFolder(const fs::path& target, std::string kind)
    : target_(normalized_folder(target)), kind_(std::move(kind)), previous_kind_(replaceable_kind(target_)) {
    std::error_code ec;
    const fs::path parent = target_.parent_path();
    // The first missing ancestor, removed again if nothing is committed.
    for (fs::path a = parent; !a.empty() && !fs::exists(a, ec); a = a.parent_path()) {
        made_parent_ = a;
        if (a == a.root_path()) break;
    }
    fs::create_directories(parent, ec);
    if (ec) throw OutputFolderError(parent.string() + ": cannot create the folder: " + reason(ec));
    clear_stale(parent, target_.filename().string());
    staging_ = sibling(target_, ".tmp-");
    fs::remove_all(staging_, ec);
    if (!fs::create_directory(staging_, ec) || ec) {
        const std::string why = ec ? reason(ec) : std::string("exists");
        if (!made_parent_.empty()) fs::remove_all(made_parent_, ec);
        throw OutputFolderError(parent.string() + ": cannot write in the folder: " + why);
    }
    remove_on_interrupt(staging_);
}

OutputFolder::~OutputFolder() {
    if (committed_) return;
    forget_on_interrupt();
    std::error_code ec;
    fs::remove_all(staging_, ec);
    // Only folders this object made, and only while empty (fs::remove refuses a non-empty one).
    for (fs::path a = target_.parent_path(); !made_parent_.empty() && a.string().size() >= made_parent_.string().size();
         a = a.parent_path())
        if (!fs::remove(a, ec)) break;
}

void OutputFolder::commit() {
    json marker = extra_;
    marker["schema"] = kOutputMarkerSchema;
    marker["kind"] = kind_;
    marker["written_by"] = "f15check";
    marker["entries"] = tree_of(staging_);  // all of it: a file added later anywhere is seen
    write_file_checked(staging_ / kOutputMarker, marker.dump(1) + "\n");
    sync_tree(staging_);
    replaceable_kind(target_);  // again: a file put in the folder while the run computed is not deleted

    const InterruptsHeld hold;
    std::error_code ec;
    const fs::path parent = target_.parent_path();
    if (!fs::exists(fs::symlink_status(target_, ec))) {
        rename_checked(staging_, target_);
    } else {
        // The old entries set aside (the marker first: a folder caught half-way has none and is
        // refused rather than mixed), the new ones moved in (the marker last), then the old removed.
        const fs::path old = sibling(target_, ".old-");
        fs::remove_all(old, ec);
        if (!fs::create_directory(old, ec)) throw std::runtime_error(old.string() + ": cannot create the folder: " + reason(ec));
        Moves moves;
        try {
            auto old_names = entries_of(target_);
            std::stable_partition(old_names.begin(), old_names.end(), [](const std::string& n) { return n == kOutputMarker; });
            for (const auto& n : old_names) moves.move(target_ / n, old / n);
            auto new_names = entries_of(staging_);
            std::stable_partition(new_names.begin(), new_names.end(), [](const std::string& n) { return n != kOutputMarker; });
            for (const auto& n : new_names) moves.move(staging_ / n, target_ / n);
        } catch (...) {
            moves.undo();
            fs::remove_all(old, ec);
            throw;
        }
        fs::remove(staging_, ec);
        fs::remove_all(old, ec);
        sync_path(target_);
    }
    sync_path(parent);
    forget_on_interrupt();
    committed_ = true;
}

}  // namespace f15::io
