#pragma once
// Shared helpers of the analysis tests: the normal-form model files and an independent
// polynomial root count (companion-matrix eigenvalues, Eigen's PolynomialSolver), so the
// catastrophe-map counts are checked by a different method than the one under test.

#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <unsupported/Eigen/Polynomials>

#include "spinscape/core/equations/EquationModel.h"
#include "SpinscapeTestPaths.h"

namespace spinscape::core::analysis::test {

inline std::shared_ptr<const DynamicalSystem> normalForm(const std::string& name) {
    return std::shared_ptr<const DynamicalSystem>(
        loadEquationModel(std::string(SPINSCAPE_RESOURCE_DIR) + "/models/normal_forms/" + name + ".json"));
}

/// Real roots of sum_k c[k] x^k (c ascending), and whether the count is unambiguous: every
/// root is either clearly real (|Im| < 1e-9) or clearly complex (|Im| > 1e-4), and the real
/// roots are at least 1e-3 apart (away from a fold, where two roots merge).
struct RootCount {
    int real = 0;
    bool clear = true;
};

inline RootCount countRealRoots(const Eigen::VectorXd& ascending) {
    Eigen::PolynomialSolver<double, Eigen::Dynamic> solver;
    solver.compute(ascending);
    RootCount rc;
    std::vector<double> reals;
    for (const auto& r : solver.roots()) {
        const double im = std::abs(r.imag());
        if (im < 1e-9) reals.push_back(r.real());
        else if (im < 1e-4) rc.clear = false;
    }
    for (std::size_t i = 0; i < reals.size(); ++i)
        for (std::size_t j = i + 1; j < reals.size(); ++j)
            if (std::abs(reals[i] - reals[j]) < 1e-3) rc.clear = false;
    rc.real = static_cast<int>(reals.size());
    return rc;
}

}  // namespace spinscape::core::analysis::test
