#pragma once
// The exclusive lock a writer holds on a result folder's name for the whole run (FINAL.tribo-lock,
// flock(2)), and the journal inside it: the writer's run id and process, and the sibling folders it
// created or displaced. A second writer to the same name is refused at once; whoever takes the lock
// next knows the previous writer is gone and reads from its journal exactly which folders were its own.
#include <filesystem>
#include <string>
#include <vector>

namespace tribo::io {

// What a writer recorded before it touched a sibling folder (names relative to the parent folder).
struct Journal {
    std::string run_id;
    long pid = -1;
    std::string started;                  // the process's start time (/proc/PID/stat field 22)
    std::vector<std::string> staging;     // folders it created to write into
    std::vector<std::string> displaced;   // where an earlier result was moved while being replaced
};

class DestinationLock {
public:
    // Takes the lock on `final_path` or throws InputError (exit 2) naming the folder and the writer
    // that holds it. The previous writer's journal, if it left one (it was killed), is in previous().
    explicit DestinationLock(const std::filesystem::path& final_path);
    ~DestinationLock();
    DestinationLock(const DestinationLock&) = delete;
    DestinationLock& operator=(const DestinationLock&) = delete;

    const Journal& previous() const { return previous_; }
    // Starts this writer's journal (its run id and process), replacing the previous writer's once
    // the caller has cleaned up after it.
    void start_journal(const std::string& run_id);
    // Appends "staging" or "displaced" and a sibling's name before the caller acts on that folder.
    // One write(2) of one line, so that a kill leaves the line whole or absent.
    void record(const std::string& kind, const std::string& name);
    // Unlinks the lock file and releases the lock (idempotent).
    void release();

    static std::filesystem::path lock_path(const std::filesystem::path& final_path);

private:
    std::filesystem::path path_;
    int fd_ = -1, parent_fd_ = -1;
    long journal_size_ = 0;
    Journal previous_;
};

// This process's start time in clock ticks since boot, as text ("" if unknown); with the pid it
// names one process even after the pid is reused.
std::string process_start_time(long pid);
// True if process `pid` is alive and started at `started` (when given).
bool process_alive(long pid, const std::string& started = "");

}  // namespace tribo::io
