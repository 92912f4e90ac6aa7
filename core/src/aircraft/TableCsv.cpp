#include "spinscape/core/aircraft/TableCsv.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/InputFile.h"
#include "spinscape/core/io/NumberText.h"

namespace spinscape::core {

namespace {

struct Line {
    int number;
    std::vector<std::string> cells;
};

std::string trim(const std::string& s) {
    const size_t a = s.find_first_not_of(" \t\r");
    if (a == std::string::npos) return "";
    return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

std::vector<std::string> splitCells(const std::string& text) {
    std::vector<std::string> cells;
    std::stringstream ss(text);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(trim(cell));
    if (!text.empty() && text.back() == ',') cells.push_back("");
    return cells;
}

class Reader {
public:
    explicit Reader(const std::filesystem::path& path) : path_(path) {}
    [[noreturn]] void fail(int line, const std::string& problem) const {
        throw InputError(path_.string() + ": line " + std::to_string(line) + ": " + problem);
    }
    double number(const Line& l, size_t k) const {
        const std::string& cell = l.cells[k];
        if (cell.empty()) fail(l.number, "cell " + std::to_string(k + 1) + " is empty");
        // The one number grammar: a cell cut short ("0.") or in hex is not a number.
        const auto v = parseNumberText(cell);
        if (!v) {
            const bool special = cell.find("nan") != std::string::npos || cell.find("inf") != std::string::npos;
            // Built with append(): GCC 12 -O3 warns falsely (-Wrestrict) on "'" + string.
            std::string m(1, '\'');
            m.append(excerpt(cell)).append("' is not a ").append(special ? "finite number (NaN or infinity)" : "number");
            fail(l.number, m);
        }
        return *v;
    }
    std::vector<Line> read() const {
        std::istringstream in(readInputFile(path_, "the table file"));
        std::vector<Line> lines;
        std::string text;
        for (int n = 1; std::getline(in, text); ++n) {
            const std::string t = trim(text);
            if (t.empty() || t[0] == '#') continue;
            lines.push_back({n, splitCells(t)});
        }
        if (lines.empty()) fail(1, "the file has no header and no data");
        return lines;
    }
    void checkIncreasing(const std::vector<double>& nodes, const std::vector<int>& lines,
                         const std::string& axis) const {
        for (size_t i = 1; i < nodes.size(); ++i) {
            if (!(nodes[i] > nodes[i - 1])) {
                std::ostringstream m;
                m << "axis " << axis << " is not strictly increasing: " << nodes[i] << " after " << nodes[i - 1];
                fail(lines[i], m.str());
            }
        }
    }

private:
    std::filesystem::path path_;
};

void parseMatrix(const Reader& r, const std::vector<Line>& lines, TableCsv& t) {
    const Line& h = lines[0];
    // "Cn[1];rows=alpha[deg];cols=beta[deg]" followed by the column nodes.
    std::vector<std::string> parts;
    std::stringstream ss(h.cells[0]);
    for (std::string p; std::getline(ss, p, ';');) parts.push_back(trim(p));
    if (parts.size() != 3 || parts[1].rfind("rows=", 0) != 0 || parts[2].rfind("cols=", 0) != 0) {
        r.fail(h.number, "matrix header must be 'name[unit];rows=var[unit];cols=var[unit],nodes...'");
    }
    std::string name, unit;
    if (!splitNameUnit(parts[0], t.value_name, t.value_unit)) r.fail(h.number, "value column '" + parts[0] + "' needs name[unit]");
    for (int k = 1; k <= 2; ++k) {
        if (!splitNameUnit(parts[static_cast<size_t>(k)].substr(5), name, unit)) {
            r.fail(h.number, "axis '" + parts[static_cast<size_t>(k)] + "' needs name[unit]");
        }
        t.axis_names.push_back(name);
        t.axis_units.push_back(unit);
    }
    t.nodes.assign(2, {});
    t.node_lines.assign(2, {});
    for (size_t k = 1; k < h.cells.size(); ++k) {
        t.nodes[1].push_back(r.number(h, k));
        t.node_lines[1].push_back(h.number);
    }
    if (t.nodes[1].size() < 2) r.fail(h.number, "the matrix header lists fewer than 2 column nodes");
    r.checkIncreasing(t.nodes[1], t.node_lines[1], t.axis_names[1]);
    for (size_t i = 1; i < lines.size(); ++i) {
        const Line& l = lines[i];
        if (l.cells.size() != t.nodes[1].size() + 1) {
            r.fail(l.number, "wrong number of cells: " + std::to_string(l.cells.size()) + " instead of " +
                                 std::to_string(t.nodes[1].size() + 1) + " (row node + one value per column)");
        }
        t.nodes[0].push_back(r.number(l, 0));
        t.node_lines[0].push_back(l.number);
        for (size_t k = 1; k < l.cells.size(); ++k) t.values.push_back(r.number(l, k));
    }
    if (t.nodes[0].size() < 2) r.fail(lines.back().number, "the matrix has fewer than 2 rows");
    r.checkIncreasing(t.nodes[0], t.node_lines[0], t.axis_names[0]);
}

void parseLong(const Reader& r, const std::vector<Line>& lines, int dimension, TableCsv& t) {
    const Line& h = lines[0];
    const size_t columns = static_cast<size_t>(dimension) + 1;
    if (h.cells.size() != columns) {
        r.fail(h.number, "header has " + std::to_string(h.cells.size()) + " columns; a table of " +
                             std::to_string(dimension) + " axes needs " + std::to_string(columns));
    }
    std::string name, unit;
    for (size_t k = 0; k < columns; ++k) {
        if (!splitNameUnit(h.cells[k], name, unit)) r.fail(h.number, "column '" + h.cells[k] + "' needs name[unit]");
        if (k + 1 < columns) {
            t.axis_names.push_back(name);
            t.axis_units.push_back(unit);
        } else {
            t.value_name = name;
            t.value_unit = unit;
        }
    }
    std::vector<std::vector<double>> rows;
    for (size_t i = 1; i < lines.size(); ++i) {
        const Line& l = lines[i];
        if (l.cells.size() != columns) {
            r.fail(l.number, "wrong number of cells: " + std::to_string(l.cells.size()) + " instead of " +
                                 std::to_string(columns));
        }
        std::vector<double> row;
        for (size_t k = 0; k < columns; ++k) row.push_back(r.number(l, k));
        rows.push_back(row);
    }
    // Nodes: the distinct values of each axis column in order of first appearance.
    t.nodes.assign(static_cast<size_t>(dimension), {});
    t.node_lines.assign(static_cast<size_t>(dimension), {});
    for (size_t k = 0; k < static_cast<size_t>(dimension); ++k) {
        std::map<double, int> seen;
        for (size_t i = 0; i < rows.size(); ++i) {
            if (seen.emplace(rows[i][k], 0).second) {
                t.nodes[k].push_back(rows[i][k]);
                t.node_lines[k].push_back(lines[i + 1].number);
            }
        }
        r.checkIncreasing(t.nodes[k], t.node_lines[k], t.axis_names[k]);
        if (t.nodes[k].size() < 2) r.fail(h.number, "axis " + t.axis_names[k] + " has fewer than 2 nodes");
    }
    size_t count = 1;
    for (const auto& n : t.nodes) count *= n.size();
    if (rows.size() != count) {
        r.fail(lines.back().number, "the grid needs " + std::to_string(count) + " rows (all combinations of the axis nodes), the file has " +
                                        std::to_string(rows.size()));
    }
    // Rows must enumerate the grid with the first axis slowest.
    for (size_t i = 0; i < rows.size(); ++i) {
        size_t rest = i;
        for (size_t k = static_cast<size_t>(dimension); k-- > 0;) {
            const size_t n = t.nodes[k].size();
            if (rows[i][k] != t.nodes[k][rest % n]) {
                r.fail(lines[i + 1].number, "rows must list the full grid with the first axis slowest; axis " +
                                                t.axis_names[k] + " is out of order here");
            }
            rest /= n;
        }
        t.values.push_back(rows[i][static_cast<size_t>(dimension)]);
    }
}

}  // namespace

bool splitNameUnit(const std::string& cell, std::string& name, std::string& unit) {
    const size_t open = cell.find('[');
    if (open == std::string::npos || open == 0 || cell.back() != ']' || cell.size() < open + 3) return false;
    name = trim(cell.substr(0, open));
    unit = trim(cell.substr(open + 1, cell.size() - open - 2));
    return !name.empty() && !unit.empty();
}

TableCsv readTableCsv(const std::filesystem::path& path, int dimension) {
    Reader r(path);
    const std::vector<Line> lines = r.read();
    TableCsv t;
    const bool matrix = lines[0].cells[0].find(";rows=") != std::string::npos;
    if (matrix) {
        if (dimension != 2) {
            r.fail(lines[0].number, "a matrix table has 2 axes but the model declares " + std::to_string(dimension));
        }
        parseMatrix(r, lines, t);
    } else {
        if (lines.size() < 3) r.fail(lines.back().number, "a table needs a header and at least 2 rows");
        parseLong(r, lines, dimension, t);
    }
    return t;
}

}  // namespace spinscape::core
