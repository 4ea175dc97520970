// The report tools' one contact with the levels-file library (format/levels_file.hpp): reading a
// table. Only table_io.cpp includes the format headers, which pull in
// Boost.Multiprecision; every other file of the report sees these light declarations.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace levels {
struct LevelsTable;
class AtomicOutput;
}
namespace cli {
class Options;
}

namespace report {

// A table as read: every cell as text (docs/levels-format.md: comment lines, one header line,
// rows; the reader also takes the older "# columns:" comment).
struct Table {
    std::string source;                          // the path as given, for messages
    std::vector<std::string> comments;           // without the leading "#"
    std::vector<std::string> columns;
    std::vector<std::vector<std::string>> rows;
    std::vector<long> row_lines;                 // file line of each row

    // The index of a column; levels::InputError naming the file and the columns it has otherwise.
    std::size_t column(const std::string& name) const;
    bool has(const std::string& name) const;
    const std::string& cell(std::size_t row, const std::string& column_name) const;
    // The first comment line without its leading blank: the file's provenance.
    std::string provenance() const;
};

// Reads a levels-format file; levels::InputError (file, line, problem) for anything malformed.
Table read_table(const std::string& path);
// The same from text (tests).
Table parse_table(const std::string& text, const std::string& name);
// The same from a table the levels-file library has read (in-process rre runs in tests).
Table table_of(const levels::LevelsTable& table);

// Writes `text` to `path` whole or not at all (levels::write_file_atomically); "-" is stdout.
void write_output(const std::string& path, const std::string& text);

// Several outputs as one transaction (levels::open_outputs, commit_together): open() after the
// options are parsed and before the work checks every path and creates its temporary file, so
// that a bad one ends the run before it starts, and refuses the same file twice
// (levels::UsageError); commit() makes all appear, or, on any failure, none. Destroyed without
// commit(), it leaves nothing behind.
class OutputSet {
public:
    OutputSet();
    ~OutputSet();
    // `options[i]` names path i in messages ("--txt").
    void open(const std::vector<std::string>& paths, const std::vector<std::string>& options);
    bool is_open() const { return !outputs_.empty(); }
    void write(std::size_t i, const std::string& text);
    void commit();

private:
    std::vector<std::unique_ptr<levels::AtomicOutput>> outputs_;
};

// The two files every table program writes: the text twin (--txt FILE) and the LaTeX table
// (--tex FILE), as one transaction (levels::open_outputs): both appear or neither does.
struct TableFiles {
    std::string txt, tex;
    // Declares --txt and --tex on `options`, both required.
    void declare(cli::Options& options);
    // After the options are parsed and before the work: checks both paths and creates their
    // temporary files, so that a bad one ends the run before it starts; the same file twice is
    // refused (levels::UsageError).
    void open();
    // Writes both and commits them together (open() first if it was not called).
    void write(const std::string& twin_text, const std::string& latex);

private:
    OutputSet outputs_;
};

}  // namespace report
