#include "spinscape/core/io/CsvTable.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/InputFile.h"
#include "spinscape/core/io/NumberText.h"

namespace spinscape::core {

namespace {
std::vector<std::string> splitCells(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}
}  // namespace

std::optional<std::size_t> CsvTable::find(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i) {
        const std::string& h = header[i];
        if (h == name || (h.size() > name.size() && h.compare(0, name.size(), name) == 0 &&
                          h[name.size()] == '['))
            return i;
    }
    return std::nullopt;
}

std::size_t CsvTable::require(const std::string& name) const {
    if (auto i = find(name)) return *i;
    std::string all;
    for (const auto& h : header) all += (all.empty() ? "" : ", ") + h;
    throw InputError(source + ": no column '" + name + "' (columns: " + all + ")");
}

std::string CsvTable::unitOf(std::size_t column) const {
    const std::string& h = header.at(column);
    const auto open = h.find('[');
    if (open == std::string::npos || h.back() != ']') return "";
    return h.substr(open + 1, h.size() - open - 2);
}

std::vector<double> CsvTable::numbers(std::size_t column) const {
    std::vector<double> values;
    values.reserve(rows.size());
    for (std::size_t r = 0; r < rows.size(); ++r) {
        const std::string& cell = rows[r][column];
        if (cell.empty()) {
            values.push_back(std::numeric_limits<double>::quiet_NaN());
            continue;
        }
        // The one number grammar (no "0." cut short); nan/inf as the result writers spell them.
        std::optional<double> v = parseNumberText(cell);
        if (!v && (cell == "nan" || cell == "-nan")) v = std::numeric_limits<double>::quiet_NaN();
        if (!v && (cell == "inf" || cell == "-inf"))
            v = (cell[0] == '-' ? -1.0 : 1.0) * std::numeric_limits<double>::infinity();
        if (!v)
            throw InputError(source + ":" + std::to_string(r + 2) + ": column '" + header[column] +
                             "': '" + excerpt(cell) + "' is not a number");
        values.push_back(*v);
    }
    return values;
}

CsvTable parseCsv(const std::string& text, const std::string& source) {
    CsvTable table;
    table.source = source;
    std::istringstream in(text);
    std::string line;
    std::size_t line_number = 0;
    while (std::getline(in, line)) {
        ++line_number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        auto cells = splitCells(line);
        if (table.header.empty()) {
            table.header = std::move(cells);
            continue;
        }
        if (cells.size() != table.header.size())
            throw InputError(source + ":" + std::to_string(line_number) + ": " +
                             std::to_string(cells.size()) + " cells, the header has " +
                             std::to_string(table.header.size()));
        table.rows.push_back(std::move(cells));
    }
    if (table.header.empty()) throw InputError(source + ": empty CSV file (no header line)");
    return table;
}

CsvTable readCsv(const std::filesystem::path& path) {
    return parseCsv(readInputFile(path, "CSV file"), path.string());
}

}  // namespace spinscape::core
