#pragma once
// Output that is never half-written: files go to a temporary name and are renamed into place;
// result folders are staged beside their final name and renamed when complete.

#include "io/input_file.h"  // read_whole_file, for the callers that copy inputs into results

#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace tribo::io {

// A result could not be written (disk full, file-size limit, permissions): exit code 1, naming the path.
class OutputError : public std::runtime_error {
public:
    OutputError(const std::string& path, const std::string& problem) : std::runtime_error(path + ": " + problem) {}
};

// Writes `content` to `path` atomically (temporary file in the same folder, then rename).
// Throws OutputError naming the path (and the system's reason) if it cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

class DestinationLock;  // io/destination_lock.h

// How a result folder may treat what is already at its final name.
enum class Replace { refuse_complete, overwrite };

// A result folder: files are written into a staging folder (`FINAL.partial-PID`); commit() moves it
// to `final`, commit_interrupted() to `FINAL.interrupted`, so that a partial result is never
// taken for a complete one and never replaces one.
// Every folder tribo writes holds a marker file (`.tribo-result`, with a run id and a state). tribo
// replaces only folders that hold it, and a complete result only with Replace::overwrite
// (`--overwrite`): a folder of the user's that merely holds a file named run.toml is never touched.
// The writer holds an exclusive lock on the final name from construction to commit
// (`FINAL.tribo-lock`): a second writer to the same name is refused at once (InputError), and commit()
// refuses again if a folder appeared at the name meanwhile, keeping this run's result at
// `FINAL.new-PID`. If no commit is made (an error), the staging folder is removed; what a process
// killed outright left is removed by the next writer to the same name, which knows from the lock's
// journal and the staging markers exactly which folders were the dead writer's staging.
class StagedDirectory {
public:
    explicit StagedDirectory(std::filesystem::path final_path, Replace replace = Replace::refuse_complete);
    ~StagedDirectory();
    StagedDirectory(const StagedDirectory&) = delete;
    StagedDirectory& operator=(const StagedDirectory&) = delete;
    std::filesystem::path file(const std::string& name) const { return staging_ / name; }
    void write(const std::string& name, const std::string& content) const;
    void commit();
    // Keeps what was computed under FINAL.interrupted (replacing an earlier interrupted result);
    // returns that path.
    std::filesystem::path commit_interrupted();
    const std::filesystem::path& final_path() const { return final_; }
    const std::string& run_id() const { return run_id_; }

private:
    void move_into_place(const std::filesystem::path& target, const std::string& state);
    // Throws InputError if `final_path` holds something this writer may not replace.
    void refuse_occupied(const std::filesystem::path& final_path) const;
    std::filesystem::path final_, staging_;
    std::string run_id_;
    Replace replace_;
    std::unique_ptr<DestinationLock> lock_;
    bool staged_ = false, committed_ = false;
};

// The marker's file name, and whether `folder` holds a marker tribo wrote.
inline constexpr const char* result_marker = ".tribo-result";
bool holds_result_marker(const std::filesystem::path& folder);

}  // namespace tribo::io
