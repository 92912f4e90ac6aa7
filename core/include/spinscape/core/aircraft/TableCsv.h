#pragma once
// Reading aerodynamic tables from CSV files (format: docs/model-format.md, "Table files").
//
// Long form (1 to 3 axes): header "alpha[deg],Cx[1]" or "alpha[deg],beta[deg],Cm[1]",
// one row per grid point, first axis slowest. Matrix form (2 axes):
// header "Cn[1];rows=alpha[deg];cols=beta[deg],-40,-30,...", then "alpha,v1,v2,...".
// Blank lines and lines starting with '#' are ignored. Units stay as written; the
// loader converts them.

#include <filesystem>
#include <string>
#include <vector>

namespace spinscape::core {

struct TableCsv {
    std::vector<std::string> axis_names;       ///< e.g. {"alpha", "beta"}
    std::vector<std::string> axis_units;       ///< as written, e.g. {"deg", "deg"}
    std::vector<std::vector<double>> nodes;    ///< per axis, strictly increasing, file units
    std::vector<std::vector<int>> node_lines;  ///< line (or 1 = header) where each node was read
    std::string value_name, value_unit;        ///< e.g. "Cn", "1"
    std::vector<double> values;                ///< first axis slowest (Table's layout)
};

/// Reads path as a table of `dimension` axes. Throws InputError
/// "<path>: line N: <problem>" for a missing file, a malformed header, a cell that is not
/// a finite number, a wrong number of cells, a non-increasing axis or an incomplete grid.
TableCsv readTableCsv(const std::filesystem::path& path, int dimension);

/// "alpha[deg]" -> {"alpha", "deg"}; false if the brackets are missing or empty.
bool splitNameUnit(const std::string& cell, std::string& name, std::string& unit);

}  // namespace spinscape::core
