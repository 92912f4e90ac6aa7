#pragma once
// An independent, minimal reader of the F-111A CSV files for tests: it does not use the
// library's CSV code, so the model can be checked against the files themselves.
#include <fstream>
#include <sstream>
#include <string>
#include <vector>
#include "SpinscapeTestPaths.h"

namespace f111a_test {

inline std::string dir() { return std::string(SPINSCAPE_RESOURCE_DIR) + "/models/f111a/"; }

/// Rows of numbers; the header line is skipped. Matrix files: row[0] is alpha.
inline std::vector<std::vector<double>> rows(const std::string& file, std::vector<double>* header_numbers = nullptr) {
    std::ifstream in(dir() + file);
    std::string line;
    std::getline(in, line);
    if (header_numbers) {
        std::stringstream hs(line);
        std::string cell;
        std::getline(hs, cell, ',');
        while (std::getline(hs, cell, ',')) header_numbers->push_back(std::stod(cell));
    }
    std::vector<std::vector<double>> out;
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        std::stringstream ss(line);
        std::vector<double> r;
        for (std::string cell; std::getline(ss, cell, ',');) r.push_back(std::stod(cell));
        out.push_back(r);
    }
    return out;
}

/// 1-D table value at row i (alpha = -10 + 5 i).
inline double value1(const std::string& name, int i) { return rows(name + ".csv")[static_cast<size_t>(i)][1]; }
/// 2-D table value at alpha row i, beta column j (beta = -40 + 10 j).
inline double value2(const std::string& name, int i, int j) {
    return rows(name + "_alpha_beta.csv")[static_cast<size_t>(i)][static_cast<size_t>(j) + 1];
}

}  // namespace f111a_test
