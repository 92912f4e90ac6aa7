// The compute panels' computations in the study file (ComputationArchive.h): every kind
// round-trips with its spec, provenance and result bit for bit, a malformed entry is
// reported by its JSON path and loses nothing else, and a changed input marks it stale.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "spinscape/core/continuation/Continuation.h"
#include "spinscape/core/study/ComputationArchive.h"
#include "spinscape/core/study/ComputationRunner.h"
#include "spinscape/core/study/Study.h"
#include "spinscape/core/study/StudyFile.h"
#include "ScratchFolder.h"

namespace {

using namespace spinscape::core;
using namespace spinscape::core::study;
namespace cont = spinscape::core::continuation;
namespace fs = std::filesystem;
using nlohmann::json;

// Values a decimal text form easily gets wrong: no short decimal, extremes, signed zero,
// NaN and infinities.
double awkward(int i) {
    const double values[] = {1.0 / 3.0, 0.1 + 0.2, -0.0, std::numeric_limits<double>::denorm_min(),
                             std::numeric_limits<double>::max(), -std::numeric_limits<double>::infinity(),
                             std::numeric_limits<double>::quiet_NaN(), std::nextafter(1.0, 2.0), 6.02214076e23,
                             -std::acos(-1.0) / 7.0};
    return values[static_cast<std::size_t>(i) % (sizeof values / sizeof values[0])] * (i < 10 ? 1.0 : 1.0 + i);
}

Vector awkwardVector(int n, int seed) {
    Vector v(n);
    for (int i = 0; i < n; ++i) v[i] = awkward(seed + i);
    return v;
}

// A computation whose every spec member differs from its default, and a result whose
// every member holds something, for kind `kind`.
std::pair<Computation, Result> populated(Study& study, ComputationKind kind, int seed) {
    Computation c;
    c.name = "computation " + std::to_string(seed);
    c.kind = kind;
    c.model = {"alflex", ""};
    c.system = study.model(c.model);
    const auto n = c.system->stateCount();
    const auto m = c.system->parameterCount();
    c.options.ds = awkward(seed);
    c.options.state_scale = {awkward(seed + 1), 2.5};
    c.options.method = cont::ContinuationMethod::Kubicek;
    c.continuation.problem = cont::makeProblem(c.system, "delta_a", c.system->defaultParameters(),
                                               awkwardVector(static_cast<int>(n), seed), -0.3, 0.3);
    c.continuation.problem.start_state[0] = -0.0;
    c.continuation.random_starts = 7 + seed;
    c.curve.problem.system = c.system;
    c.curve.problem.parameters = awkwardVector(static_cast<int>(m), seed + 2);
    c.curve.problem.free_parameters = {1, 2};
    c.simulation.initial_state = awkwardVector(static_cast<int>(n), seed + 3);
    c.simulation.schedule.channels.resize(1);
    c.simulation.schedule.channels[0].parameter = "delta_e";
    c.simulation.schedule.channels[0].command.terms.resize(1);
    c.simulation.schedule.channels[0].command.terms[0].kind = SignalTerm::Kind::Doublet;
    c.simulation.schedule.channels[0].command.terms[0].table = {{0.0, awkward(seed)}, {1.0, 2.0}};
    c.simulation.schedule.channels[0].feedback.push_back({"p", awkward(seed + 4), {}, "alpha", {{0.1, 0.2}}});
    c.basin.x_axis = {"alpha", -10.0, awkward(seed + 5), 3};
    c.basin.more_axes.push_back({"beta", 0.0, 1.0, 2});
    c.basin.classifier.equilibria.push_back({"trim", awkwardVector(static_cast<int>(n), seed + 6)});
    c.basin_threads = 2;
    c.surface.parameter2_values = {awkward(seed + 7), 0.25};
    c.surface.seeds.push_back(awkwardVector(static_cast<int>(n), seed + 8));
    c.surface.discovery.discovery.seed = 12345678901234ULL;
    c.cycles.problem.system = c.system;
    c.cycles.problem.parameters = awkwardVector(static_cast<int>(m), seed + 9);
    c.cycles.start.orbit.mesh = awkwardVector(3, seed);
    c.cycles.start.orbit.nodes = Matrix::Constant(2, 5, awkward(seed + 1));
    c.cycles.start.equilibrium_eigenvalues = Eigen::VectorXcd::Constant(2, {awkward(seed), -1.5});
    c.provenance = {seed, 1, 17, 0, "HB"};
    c.trim.spec.condition = TrimCondition::Turn;
    c.trim.spec.bank_rad = awkward(seed + 10);
    c.trim.spec.free_parameters = {"delta_a"};
    c.trim.state = awkwardVector(static_cast<int>(n), seed + 11);
    c.trim.options.max_iterations = 17 + seed;
    c.map.counts.steps1 = 3 + seed;
    c.map.counts.parameter2_max = awkward(seed + 12);
    c.map.counts.discovery.accept_outside_box = true;
    c.map.curves = false;
    c.surface_counts.emplace();
    c.surface_counts->steps2 = 5 + seed;

    Result r;
    r.status = ResultStatus::Finished;
    r.message = "from seed " + std::to_string(seed);
    r.seconds = awkward(seed + 2);
    cont::Branch b;
    b.parameters = awkwardVector(static_cast<int>(m), seed);
    b.points.resize(3);
    for (std::size_t i = 0; i < b.points.size(); ++i) {
        b.points[i].state = awkwardVector(static_cast<int>(n), seed + static_cast<int>(i));
        b.points[i].parameter = awkward(seed + static_cast<int>(i));
        b.points[i].eigenvalues = Eigen::VectorXcd::Constant(2, {awkward(static_cast<int>(i)), 3.0});
        b.points[i].stability.label = i == 1 ? "UL" : "S";
    }
    b.special_points.resize(1);
    b.special_points[0].type = cont::SpecialPointType::HB;
    b.special_points[0].lyapunov = awkward(seed + 3);
    b.stop_forward = cont::StopReason::BoundReached;
    r.branches = {b, b};
    r.branch_origins = {"start", "mirror"};
    r.curves.resize(1);
    r.curves[0].points.resize(2);
    r.curves[0].points[1].kappa = awkward(seed + 4);
    r.simulation.emplace();
    r.simulation->times = {0.0, awkward(seed), 0.04};
    r.simulation->columns.push_back(c.system->states()[0]);
    r.simulation->rows = {1.0, awkward(seed + 1), 3.0};
    r.basin.emplace();
    r.basin->labels = {"trim", "divergent"};
    r.basin->cells = {{0, awkward(seed), 1.0, 2.0}, {-1, 0.0, 0.0, 0.0}};
    r.surface.emplace();
    r.surface->triangles = {{0u, 1u, 4000000000u}};
    r.surface->fold_curves.resize(1);
    r.surface->fold_curves[0].points.push_back({awkwardVector(2, seed), 0.5, awkward(seed + 5)});
    r.cycle_families.resize(1);
    r.cycle_families[0].orbits.resize(1);
    r.cycle_families[0].orbits[0].orbit.nodes = Matrix::Constant(3, 4, awkward(seed + 6));
    r.cycle_families[0].orbits[0].multipliers = Eigen::VectorXcd::Constant(3, {awkward(seed + 7), 0.5});
    r.trim.emplace();
    r.trim->status = TrimStatus::Converged;
    r.trim->x = awkwardVector(static_cast<int>(n), seed + 13);
    r.trim->eigenvalues = {{awkward(seed), 2.0}, {-0.0, -2.0}};
    r.trim->warnings = {"alpha near the table edge"};
    r.counts.emplace();
    r.counts->counts = Eigen::MatrixXi::Constant(2, 3, seed);
    r.counts->counts(1, 2) = -1;
    r.counts->stable_counts = Eigen::MatrixXi::Constant(2, 3, 1);
    r.map.emplace();
    r.map->grid = *r.counts;
    r.map->regions.push_back({3, 5 + seed, awkward(seed + 14), 0.25});
    r.map->count_changes_on_folds = 7;
    return {c, r};
}

std::vector<ComputationKind> everyKind() {
    std::vector<ComputationKind> kinds;
    for (int k = 0; toString(static_cast<ComputationKind>(k)) != "?"; ++k) kinds.push_back(static_cast<ComputationKind>(k));
    return kinds;
}

fs::path tempStudy(const std::string& name) {
    static const fs::path dir = spinscape::testing::scratchFolder("study-computations");
    return dir / name;
}

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b)); }

TEST(StudyComputations, EveryKindRoundTripsBitForBit) {
    Study study;
    StudyFile file;
    const auto kinds = everyKind();
    ASSERT_GE(kinds.size(), 6u);
    for (std::size_t k = 0; k < kinds.size(); ++k) {
        auto [c, r] = populated(study, kinds[k], static_cast<int>(k) + 1);
        c.id = static_cast<int>(k) * 2 + 3;  // ids need not be dense
        file.computations.push_back({c, r, computationFingerprint(c), false});
    }
    const fs::path path = tempStudy("every-kind.json");
    writeStudyFile(file, path, path.parent_path());
    const StudyFile back = readStudyFile(path);
    EXPECT_TRUE(back.computation_warnings.empty()) << back.computation_warnings.front();
    ASSERT_EQ(back.computations.size(), kinds.size());
    for (std::size_t k = 0; k < kinds.size(); ++k) {
        const auto& was = file.computations[k];
        const auto& now = back.computations[k];
        SCOPED_TRACE(std::string(toString(kinds[k])));
        EXPECT_EQ(now.computation.kind, kinds[k]);
        EXPECT_EQ(now.computation.id, was.computation.id);
        EXPECT_EQ(now.computation.name, was.computation.name);
        EXPECT_EQ(now.computation.provenance.describe(), was.computation.provenance.describe());
        EXPECT_FALSE(now.stale);
        ASSERT_TRUE(now.computation.system);
        EXPECT_EQ(now.computation.continuation.problem.system, now.computation.system);
        EXPECT_EQ(computationInputsJson(now.computation).dump(), computationInputsJson(was.computation).dump());
        EXPECT_EQ(resultJson(now.result).dump(), resultJson(was.result).dump());
        // The JSON text could hide a lossy pair of conversions: compare the doubles' bits.
        const auto& pb = was.result.branches[0].points;
        const auto& qb = now.result.branches[0].points;
        ASSERT_EQ(qb.size(), pb.size());
        for (std::size_t i = 0; i < pb.size(); ++i) {
            EXPECT_TRUE(sameBits(qb[i].parameter, pb[i].parameter)) << i;
            for (Eigen::Index s = 0; s < pb[i].state.size(); ++s) EXPECT_TRUE(sameBits(qb[i].state[s], pb[i].state[s]));
            EXPECT_EQ(qb[i].eigenvalues, pb[i].eigenvalues);
        }
        const Vector& x0 = was.computation.continuation.problem.start_state;
        const Vector& x1 = now.computation.continuation.problem.start_state;
        ASSERT_EQ(x1.size(), x0.size());
        int negative_zeros = 0;
        for (Eigen::Index i = 0; i < x0.size(); ++i) {
            EXPECT_TRUE(sameBits(x1[i], x0[i])) << i;  // -0.0 stays negative, NaN stays NaN
            negative_zeros += x0[i] == 0.0 && std::signbit(x0[i]);
        }
        EXPECT_GE(negative_zeros, 1);
        EXPECT_TRUE(sameBits(now.computation.options.ds, was.computation.options.ds));
        const Matrix& n0 = was.computation.cycles.start.orbit.nodes;
        const Matrix& n1 = now.computation.cycles.start.orbit.nodes;
        ASSERT_EQ(n1.rows(), n0.rows());
        ASSERT_EQ(n1.cols(), n0.cols());
        for (Eigen::Index i = 0; i < n0.size(); ++i) EXPECT_TRUE(sameBits(n1.data()[i], n0.data()[i]));
        EXPECT_EQ(now.result.surface->triangles, was.result.surface->triangles);
        EXPECT_EQ(now.computation.surface.discovery.discovery.seed, 12345678901234ULL);
        // Trim, map and surface-count members (kinds added after the archive's first lists).
        EXPECT_EQ(now.computation.trim.spec.condition, TrimCondition::Turn);
        EXPECT_TRUE(sameBits(now.computation.trim.spec.bank_rad, was.computation.trim.spec.bank_rad));
        EXPECT_EQ(now.computation.trim.spec.free_parameters, was.computation.trim.spec.free_parameters);
        EXPECT_EQ(now.computation.trim.options.max_iterations, was.computation.trim.options.max_iterations);
        EXPECT_EQ(now.computation.map.counts.steps1, was.computation.map.counts.steps1);
        EXPECT_TRUE(now.computation.map.counts.discovery.accept_outside_box);
        EXPECT_FALSE(now.computation.map.curves);
        ASSERT_TRUE(now.computation.surface_counts);
        EXPECT_EQ(now.computation.surface_counts->steps2, was.computation.surface_counts->steps2);
        ASSERT_TRUE(now.result.trim && now.result.counts && now.result.map);
        EXPECT_EQ(now.result.trim->status, TrimStatus::Converged);
        ASSERT_EQ(now.result.trim->eigenvalues.size(), was.result.trim->eigenvalues.size());
        for (std::size_t i = 0; i < was.result.trim->eigenvalues.size(); ++i) {
            EXPECT_TRUE(sameBits(now.result.trim->eigenvalues[i].real(), was.result.trim->eigenvalues[i].real()));
            EXPECT_TRUE(sameBits(now.result.trim->eigenvalues[i].imag(), was.result.trim->eigenvalues[i].imag()));
        }
        EXPECT_TRUE(std::signbit(now.result.trim->eigenvalues[1].real()));
        EXPECT_EQ(now.result.trim->warnings, was.result.trim->warnings);
        EXPECT_EQ(now.result.counts->counts, was.result.counts->counts);
        EXPECT_EQ(now.result.map->grid.stable_counts, was.result.map->grid.stable_counts);
        ASSERT_EQ(now.result.map->regions.size(), 1u);
        EXPECT_EQ(now.result.map->regions[0].nodes, was.result.map->regions[0].nodes);
        EXPECT_EQ(now.result.map->count_changes_on_folds, 7);
    }
}

TEST(StudyComputations, AComputedBranchReopensEqualAndIsRestoredIntoAStudy) {
    Study study;
    Computation c;
    c.name = "roll";
    c.model = {"alflex", ""};
    c.system = study.model(c.model);
    c.continuation.problem = cont::makeProblem(c.system, "delta_a", c.system->defaultParameters(),
                                               c.system->defaultState(), -20.0 / kDegPerRad, 20.0 / kDegPerRad);
    c.id = study.add(c);
    study.setResult(c.id, runComputation(*study.find(c.id)));
    ASSERT_EQ(study.result(c.id).status, ResultStatus::Finished);
    ASSERT_GT(study.result(c.id).branches.at(0).points.size(), 10u);
    StudyFile file;
    file.computations.push_back({*study.find(c.id), study.result(c.id), computationFingerprint(*study.find(c.id)), false});
    const fs::path path = tempStudy("branch.json");
    writeStudyFile(file, path, path.parent_path());
    StudyFile back = readStudyFile(path);
    ASSERT_EQ(back.computations.size(), 1u);
    Study reopened;
    reopened.restore(back.computations[0].computation, back.computations[0].result);
    const auto& a = study.result(c.id).branches[0];
    const auto& b = reopened.result(c.id).branches[0];
    ASSERT_EQ(a.points.size(), b.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) {
        EXPECT_EQ(a.points[i].state, b.points[i].state);
        EXPECT_EQ(a.points[i].parameter, b.points[i].parameter);
        EXPECT_EQ(a.points[i].eigenvalues, b.points[i].eigenvalues);
    }
    EXPECT_EQ(a.special_points.size(), b.special_points.size());
    // A new computation after the restored one never reuses its id.
    EXPECT_GT(reopened.add(c), c.id);
    EXPECT_THROW(reopened.restore(back.computations[0].computation, {}), std::invalid_argument);
}

TEST(StudyComputations, AMalformedEntryIsNamedAndLosesNothingElse) {
    Study study;
    StudyFile file;
    for (int k = 0; k < 3; ++k) {
        auto [c, r] = populated(study, ComputationKind::Continuation, k + 1);
        c.id = k + 1;
        file.computations.push_back({c, r, computationFingerprint(c), false});
    }
    const fs::path path = tempStudy("malformed.json");
    writeStudyFile(file, path, path.parent_path());
    json root;
    std::ifstream(path) >> root;
    root["computations"][1]["spec"]["options"]["ds"] = "small";
    const json bad_entry = root["computations"][1];
    StudyFile back = parseStudyFile(root, "s.json");
    ASSERT_EQ(back.computation_warnings.size(), 1u);
    EXPECT_NE(back.computation_warnings[0].find("s.json: /computations/1/spec/options/ds"), std::string::npos)
        << back.computation_warnings[0];
    ASSERT_EQ(back.computations.size(), 2u);
    EXPECT_EQ(back.computations[0].computation.id, 1);
    EXPECT_EQ(back.computations[1].computation.id, 3);
    EXPECT_EQ(resultJson(back.computations[1].result).dump(), resultJson(file.computations[2].result).dump());
    // Saved again, the unreadable entry is written back as it was.
    const json again = toJson(back);
    ASSERT_EQ(again["computations"].size(), 3u);
    EXPECT_EQ(again["computations"][2], bad_entry);
    // An unknown kind names the field and the kinds this build knows.
    root["computations"][1] = again["computations"][0];
    root["computations"][1]["id"] = 9;
    root["computations"][1]["kind"] = "teleport";
    back = parseStudyFile(root, "s.json");
    ASSERT_EQ(back.computation_warnings.size(), 1u);
    EXPECT_NE(back.computation_warnings[0].find("/computations/1/kind: unknown kind \"teleport\""), std::string::npos);
    EXPECT_NE(back.computation_warnings[0].find("continuation"), std::string::npos);
}

TEST(StudyComputations, AChangedInputMarksTheResultStaleAndARenameDoesNot) {
    Study study;
    auto [c, r] = populated(study, ComputationKind::Cycles, 4);
    c.id = 1;
    StudyFile file;
    file.computations.push_back({c, r, computationFingerprint(c), false});
    json root = toJson(file);
    root["computations"][0]["name"] = "renamed";
    EXPECT_FALSE(parseStudyFile(root, "s.json").computations.at(0).stale);
    root["computations"][0]["spec"]["cycles"]["options"]["ntst"] = 80;
    const StudyFile edited = parseStudyFile(root, "s.json");
    ASSERT_EQ(edited.computations.size(), 1u);
    EXPECT_TRUE(edited.computations[0].stale);
    EXPECT_EQ(edited.computations[0].computation.cycles.options.ntst, 80);
    // Saved stale, it stays stale: the old fingerprint is kept.
    EXPECT_TRUE(parseStudyFile(toJson(edited), "s.json").computations.at(0).stale);
}

}  // namespace
