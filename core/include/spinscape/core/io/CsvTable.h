#pragma once
// Reading the CSV files Spinscape writes (branches, curves, time histories) back in, e.g.
// to draw a session's figures from its runs' outputs. Columns are found by variable name:
// "p" matches the header "p[deg/s]".

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace spinscape::core {

struct CsvTable {
    std::string source;                          ///< file name, for messages
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;  ///< each row has header.size() cells

    /// Column whose header is `name` or starts with `name[`; nullopt if none.
    std::optional<std::size_t> find(const std::string& name) const;
    /// Same, or InputError naming the file and listing the columns.
    std::size_t require(const std::string& name) const;
    /// The unit in brackets of column i ("deg/s" for "p[deg/s]"), "" if none.
    std::string unitOf(std::size_t column) const;
    /// Numbers of column i; empty cells are NaN; other text is an InputError naming
    /// file:line and the column.
    std::vector<double> numbers(std::size_t column) const;
};

/// Parses comma-separated text with a header line (no quoting: Spinscape writes none).
/// Rows with a different number of cells are an InputError naming source:line.
CsvTable parseCsv(const std::string& text, const std::string& source);
CsvTable readCsv(const std::filesystem::path& path);

}  // namespace spinscape::core
