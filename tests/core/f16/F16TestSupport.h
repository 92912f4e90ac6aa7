#pragma once
// Shared helpers of the F-16 validation tests: the built-in model, CSV rows of the data files.

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/aircraft/F16Aerodynamics.h"
#include "SpinscapeTestPaths.h"

namespace spinscape::core::testing {

/// Rows of a CSV with a header, as name -> cell text (no quoting needed in our data files).
inline std::vector<std::map<std::string, std::string>> readCsvRows(const std::string& path) {
    std::ifstream in(path);
    std::vector<std::map<std::string, std::string>> rows;
    std::string line;
    std::vector<std::string> header;
    while (std::getline(in, line)) {
        std::vector<std::string> cells;
        std::stringstream ss(line);
        std::string c;
        while (std::getline(ss, c, ',')) cells.push_back(c);
        if (header.empty()) {
            header = cells;
            continue;
        }
        std::map<std::string, std::string> row;
        for (size_t j = 0; j < header.size(); ++j) row[header[j]] = j < cells.size() ? cells[j] : "";
        rows.push_back(std::move(row));
    }
    return rows;
}

inline std::string f16Dir() { return std::string(SPINSCAPE_RESOURCE_DIR) + "/models/f16"; }

inline AircraftData loadF16() {
    registerF16Aerodynamics();
    return loadAircraftData(builtinModelFile("f16"));
}

}  // namespace spinscape::core::testing
