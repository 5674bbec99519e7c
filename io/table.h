#pragma once
// Tables of results: CSV rows with their units in the column names, aligned text and Markdown.

#include <string>
#include <vector>

namespace tribo::io {

// Rows to write as CSV: header of column names with units, rows of numbers or text (the reader of
// CSV files is input::CsvTable).
struct CsvRows {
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
    CsvRows csv;
    std::vector<std::string> notes;
};
std::string print(const Table& t);     // title, aligned table, notes
std::string markdown(const Table& t);  // ### title, Markdown table, notes

std::string sci(double v, int digits = 4);  // 1.2345e-05
std::string fixed(double v, int digits = 3);

}  // namespace tribo::io
