// Serialisation of basin jobs and results (display units, named states and parameters), so a
// chunk is a self-contained file that any machine with the model can run.
#include <cmath>
#include <ostream>

#include "spinscape/core/Error.h"
#include "spinscape/core/WorkLimit.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/core/simulation/Basin.h"
#include "spinscape/core/simulation/JsonCursor.h"
#include "spinscape/core/simulation/ScenarioFile.h"

namespace spinscape::core {
namespace {
nlohmann::json named(const std::vector<Variable>& vars, const Vector& v) {
    nlohmann::json j = nlohmann::json::object();
    for (size_t i = 0; i < vars.size(); ++i) j[vars[i].name] = vars[i].toDisplay(v[i]);
    return j;
}
Vector unnamed(const JsonCursor& c, const std::vector<Variable>& vars, const Vector& defaults) {
    Vector v = defaults;
    for (const auto& key : c.keys()) {
        size_t i = 0;
        while (i < vars.size() && vars[i].name != key) ++i;
        if (i == vars.size()) c.child(key).fail("unknown name '" + key + "'");
        v[static_cast<Eigen::Index>(i)] = vars[i].fromDisplay(c.child(key).number());
    }
    return v;
}
nlohmann::json axisJson(const BasinAxis& a) {
    return {{"name", a.name}, {"lo", a.lo}, {"hi", a.hi}, {"count", a.count}};
}
// A whole number in [lo, hi], checked before the cast (a double beyond int is undefined).
int wholeIn(const JsonCursor& c, double lo, double hi) {
    const double v = c.number();
    if (v != std::floor(v) || v < lo || v > hi)
        c.fail("must be a whole number in [" + formatCount(lo) + ", " + formatCount(hi) + "]");
    return static_cast<int>(v);
}
BasinAxis axisFrom(const JsonCursor& c) {
    c.allowOnly({"name", "lo", "hi", "count"});
    BasinAxis a;
    a.name = c.child("name").string();
    a.lo = c.child("lo").number();
    a.hi = c.child("hi").number();
    a.count = wholeIn(c.child("count"), 1, 100000);
    return a;
}
}  // namespace

nlohmann::json toJson(const BasinJob& job, const DynamicalSystem& system) {
    nlohmann::json eq = nlohmann::json::array();
    for (const auto& e : job.classifier.equilibria)
        eq.push_back({{"label", e.label}, {"state", named(system.states(), e.x)}});
    const auto& c = job.classifier;
    nlohmann::json out = {{"format", "spinscape-basin-job"},
            {"version", 1},
            {"model", job.model},
            {"formulation", job.formulation},
            {"state", named(system.states(), job.x0)},
            {"parameters", named(system.parameters(), job.parameters)},
            {"x_axis", axisJson(job.x_axis)},
            {"y_axis", axisJson(job.y_axis)},
            {"duration", job.duration},
            {"integrator",
             {{"method", toString(job.integrator.kind)},
              {"dt", job.integrator.dt},
              {"rtol", job.integrator.rtol},
              {"atol", job.integrator.atol}}},
            {"output_interval", job.output_interval},
            {"classifier",
             {{"equilibria", eq},
              {"distance_tol", c.distance_tol},
              {"rate_tol", c.rate_tol},
              {"divergence_norm", c.divergence_norm},
              {"recurrence_tol", c.recurrence_tol},
              {"tail_fraction", c.tail_fraction},
              {"newton_convergence_test", c.newton_convergence_test},
              {"capture_radius", c.capture_radius},
              {"capture_ratio", c.capture_ratio}}},
            {"chunk", {{"i_begin", job.i_begin}, {"i_end", job.iEnd()},
                       {"j_begin", job.j_begin}, {"j_end", job.jEnd()}}}};
    if (!job.more_axes.empty()) {  // N-D grids only, so 2-D job files stay as they were
        for (const auto& a : job.more_axes) out["more_axes"].push_back(axisJson(a));
        out["chunk"]["l_begin"] = job.l_begin;
        out["chunk"]["l_end"] = job.lEnd();
    }
    return out;
}

BasinJob basinJobFromJson(const nlohmann::json& j, const std::string& file,
                          const DynamicalSystem& system, bool allow_large) {
    JsonCursor root(j, file);
    root.allowOnly({"format", "version", "model", "formulation", "state", "parameters", "x_axis",
                    "y_axis", "more_axes", "duration", "integrator", "output_interval",
                    "classifier", "chunk", "description"});
    if (root.string("format", "spinscape-basin-job") != "spinscape-basin-job")
        root.child("format").fail("expected \"spinscape-basin-job\"");
    BasinJob job;
    job.model = root.string("model", "");
    job.formulation = root.string("formulation", "");
    job.x0 = root.has("state") ? unnamed(root.child("state"), system.states(), system.defaultState())
                               : system.defaultState();
    job.parameters = root.has("parameters")
                         ? unnamed(root.child("parameters"), system.parameters(),
                                   system.defaultParameters())
                         : system.defaultParameters();
    job.x_axis = axisFrom(root.child("x_axis"));
    job.y_axis = axisFrom(root.child("y_axis"));
    if (root.has("more_axes"))
        for (size_t k = 0; k < root.child("more_axes").size(); ++k)
            job.more_axes.push_back(axisFrom(root.child("more_axes").at(k)));
    job.duration = root.number("duration", job.duration);
    job.output_interval = root.number("output_interval", job.output_interval);
    if (root.has("integrator")) {
        JsonCursor in = root.child("integrator");
        in.allowOnly({"method", "dt", "rtol", "atol"});
        job.integrator.kind = parseIntegratorKind(in.string("method", "rk4"), file + ": /integrator/method");
        job.integrator.dt = in.number("dt", job.integrator.dt);
        job.integrator.rtol = in.number("rtol", job.integrator.rtol);
        job.integrator.atol = in.number("atol", job.integrator.atol);
    }
    if (root.has("classifier")) {
        JsonCursor c = root.child("classifier");
        c.allowOnly({"equilibria", "distance_tol", "rate_tol", "divergence_norm",
                     "recurrence_tol", "tail_fraction", "newton_convergence_test",
                     "capture_radius", "capture_ratio"});
        auto& o = job.classifier;
        if (c.has("equilibria"))
            for (size_t k = 0; k < c.child("equilibria").size(); ++k) {
                JsonCursor e = c.child("equilibria").at(k);
                e.allowOnly({"label", "state"});
                o.equilibria.push_back({e.child("label").string(),
                                        unnamed(e.child("state"), system.states(),
                                                Vector::Zero(system.stateCount()))});
            }
        o.distance_tol = c.number("distance_tol", o.distance_tol);
        o.rate_tol = c.number("rate_tol", o.rate_tol);
        o.divergence_norm = c.number("divergence_norm", o.divergence_norm);
        o.recurrence_tol = c.number("recurrence_tol", o.recurrence_tol);
        o.tail_fraction = c.number("tail_fraction", o.tail_fraction);
        o.newton_convergence_test = c.boolean("newton_convergence_test", o.newton_convergence_test);
        o.capture_radius = c.number("capture_radius", o.capture_radius);
        o.capture_ratio = c.number("capture_ratio", o.capture_ratio);
    }
    if (root.has("chunk")) {
        JsonCursor c = root.child("chunk");
        c.allowOnly({"i_begin", "i_end", "j_begin", "j_end", "l_begin", "l_end"});
        auto index = [&](const char* key, int fallback) {
            return c.has(key) ? wholeIn(c.child(key), -1, 100000) : fallback;
        };
        job.i_begin = index("i_begin", 0);
        job.i_end = index("i_end", -1);
        job.j_begin = index("j_begin", 0);
        job.j_end = index("j_end", -1);
        job.l_begin = index("l_begin", 0);
        job.l_end = index("l_end", -1);
    }
    job.allow_large = allow_large;
    try {
        job.validate(system);
    } catch (const InputError& e) {
        root.fail(e.what());
    }
    return job;
}

nlohmann::json toJson(const BasinResult& result, const DynamicalSystem& system) {
    nlohmann::json cells = nlohmann::json::array();
    for (const auto& c : result.cells) cells.push_back(c.label);
    return {{"format", "spinscape-basin-result"},
            {"version", 1},
            {"job", toJson(result.job, system)},
            {"labels", result.labels},
            {"grid", {{"nx", result.job.x_axis.count}, {"ny", result.job.y_axis.count},
                      {"layers", result.job.layers()},
                      {"order", "index = (l * ny + j) * nx + i, l the layer of the further axes; "
                                "-1 = not computed"}}},
            {"cells", cells},
            {"cancelled", result.cancelled},
            {"seconds", result.seconds}};
}

BasinResult basinResultFromJson(const nlohmann::json& j, const std::string& file,
                                const DynamicalSystem& system, bool allow_large) {
    const JsonCursor root(j, file);
    // "run" is the command's record (docs/pipeline.md): provenance, not part of the grid.
    root.allowOnly({"format", "version", "job", "labels", "grid", "cells", "cancelled", "seconds", "run"});
    if (root.string("format", "") != "spinscape-basin-result")
        root.fail("expected \"format\": \"spinscape-basin-result\" (a file written by basin --json)");
    BasinResult r;
    r.job = basinJobFromJson(root.child("job").value(), file, system, allow_large);
    const std::vector<std::string> expected = r.job.labels();
    const JsonCursor labels = root.child("labels");
    if (labels.size() != expected.size())
        labels.fail(std::to_string(labels.size()) + " labels, the job has " +
                    std::to_string(expected.size()));
    for (size_t k = 0; k < expected.size(); ++k)
        if (labels.at(k).string() != expected[k])
            labels.at(k).fail(std::string(1, '\'').append(labels.at(k).string()).append("' where the job has '")
                                  .append(expected[k]).append("'"));
    r.labels = expected;
    const size_t nx = static_cast<size_t>(r.job.x_axis.count), ny = static_cast<size_t>(r.job.y_axis.count);
    const JsonCursor cells = root.child("cells");
    if (cells.size() != nx * ny)
        cells.fail(std::to_string(cells.size()) + " cells, the grid has " + std::to_string(nx) + " x " +
                   std::to_string(ny) + " = " + std::to_string(nx * ny));
    r.cells.resize(nx * ny);
    for (size_t k = 0; k < cells.size(); ++k) {
        const double v = cells.at(k).number();
        if (v != std::floor(v) || v < -1 || v >= static_cast<double>(expected.size()))
            cells.at(k).fail("label index must be -1 (not computed) or 0.." + std::to_string(expected.size() - 1));
        const int i = static_cast<int>(k % nx), jj = static_cast<int>(k / nx);
        const bool in_chunk = i >= r.job.i_begin && i < r.job.iEnd() && jj >= r.job.j_begin && jj < r.job.jEnd();
        if (v >= 0 && !in_chunk) cells.at(k).fail("a computed cell outside the chunk's index range");
        r.cells[k].label = static_cast<int>(v);
    }
    r.cancelled = root.boolean("cancelled", false);
    r.seconds = root.number("seconds", 0.0);
    return r;
}

void writeBasinCsv(const std::string& path, const BasinResult& result,
                   const DynamicalSystem& system) {
    auto unit = [&](const std::string& name) {
        if (auto i = system.stateIndex(name)) return system.states()[*i].display_unit;
        if (auto i = system.parameterIndex(name)) return system.parameters()[*i].display_unit;
        return std::string("1");
    };
    const auto& job = result.job;
    writeFileAtomically(path, [&](std::ostream& out) {
        out.precision(10);
        out << "i,j," << job.x_axis.name << "[" << unit(job.x_axis.name) << "],"
            << job.y_axis.name << "[" << unit(job.y_axis.name) << "],";
        for (const auto& a : job.more_axes) out << a.name << "[" << unit(a.name) << "],";
        out << "label,label_index,t_end[s],period[s],distance\n";
        for (int l = 0; l < job.layers(); ++l)
            for (int j = 0; j < job.y_axis.count; ++j)
                for (int i = 0; i < job.x_axis.count; ++i) {
                    const BasinCell& c = result.cell(i, j, l);
                    out << i << ',' << j << ',' << job.x_axis.node(i) << ',' << job.y_axis.node(j) << ',';
                    for (size_t a = 0; a < job.more_axes.size(); ++a)
                        out << job.more_axes[a].node(job.layerNode(l, a)) << ',';
                    out << (c.label >= 0 ? result.labels[c.label] : "not_run") << ',' << c.label << ','
                        << c.t_end << ',' << c.period << ',' << c.distance << '\n';
                }
    });
}

}  // namespace spinscape::core
