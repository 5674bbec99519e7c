#pragma once
// Output that is never half-written: files go to a temporary name and are renamed into place;
// result folders are staged beside their final name and renamed when complete.
#include <filesystem>
#include <string>
#include <vector>

namespace tribo::app {

// Writes `content` to `path` atomically (temporary file in the same folder, then rename).
// Throws InputError naming the path if it cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& content);

// A result folder: files are written into a staging folder; commit() replaces `final` with it.
// An existing non-empty `final` must be a tribo result folder (it holds a run.toml), so that
// `--out` can never wipe a folder of the user's; every result folder writes its run.toml.
// If commit() is never called (an error), the staging folder is removed.
class StagedDirectory {
public:
    explicit StagedDirectory(std::filesystem::path final_path);
    ~StagedDirectory();
    StagedDirectory(const StagedDirectory&) = delete;
    StagedDirectory& operator=(const StagedDirectory&) = delete;
    std::filesystem::path file(const std::string& name) const { return staging_ / name; }
    void write(const std::string& name, const std::string& content) const;
    void commit();
    const std::filesystem::path& final_path() const { return final_; }

private:
    std::filesystem::path final_, staging_;
    bool committed_ = false;
};

// A CSV table: header of column names with units, rows of numbers or text.
struct CsvTable {
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
    std::string comment;  // written as leading '# ' lines
    std::string str() const;
};

// A fixed-width text table for the terminal and for Markdown reports.
struct TextTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::string str() const;       // aligned columns
    std::string markdown() const;  // | a | b |
};

// A titled table as text, Markdown and CSV, with findings printed under it.
struct Table {
    std::string title;
    TextTable text;
    CsvTable csv;
    std::vector<std::string> notes;
};
std::string print(const Table& t);     // title, aligned table, notes
std::string markdown(const Table& t);  // ### title, Markdown table, notes

std::string sci(double v, int digits = 4);  // 1.2345e-05
std::string fixed(double v, int digits = 3);

}  // namespace tribo::app
