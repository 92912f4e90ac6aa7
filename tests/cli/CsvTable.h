#pragma once
// A CSV file as header names and rows of cells, for tests that read what a command wrote.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace spinscape::testing {

struct CsvTable {
    std::vector<std::string> header;
    std::vector<std::vector<std::string>> rows;
    std::size_t column(const std::string& name) const {
        for (std::size_t i = 0; i < header.size(); ++i)
            if (header[i] == name) return i;
        ADD_FAILURE() << "no column " << name;
        return 0;
    }
};

/// The cells of one line; a trailing comma is an empty last cell.
inline std::vector<std::string> splitCsvLine(const std::string& line) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string c;
    while (std::getline(s, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

inline CsvTable readCsvTable(const std::filesystem::path& p) {
    std::ifstream in(p);
    CsvTable t;
    std::string line;
    std::getline(in, line);
    t.header = splitCsvLine(line);
    while (std::getline(in, line))
        if (!line.empty()) t.rows.push_back(splitCsvLine(line));
    return t;
}

}  // namespace spinscape::testing
