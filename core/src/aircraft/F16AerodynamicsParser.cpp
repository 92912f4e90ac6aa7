// Reading the NASA F-16 CSV layout, the "nasa-f16-low-fidelity" parser, the static engine
// map and the Stevens & Lewis atmosphere (F16Aerodynamics.h).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <mutex>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/InputFile.h"
#include "spinscape/core/io/NumberText.h"
#include "spinscape/core/Variable.h"
#include "spinscape/core/aircraft/AircraftLoader.h"
#include "spinscape/core/aircraft/F16Aerodynamics.h"

namespace spinscape::core {

namespace {

// A CSV of the NASA layout: header "row_unit,col=v1,col=v2,..." (or names), rows of numbers.
struct Grid {
    std::vector<std::string> header;
    std::vector<double> rows, cols, values;  // values row-major
};

double parseCell(std::string cell, const std::string& where) {
    while (!cell.empty() && std::isspace(static_cast<unsigned char>(cell.front()))) cell.erase(0, 1);
    while (!cell.empty() && std::isspace(static_cast<unsigned char>(cell.back()))) cell.pop_back();
    const auto v = parseNumberText(cell);  // the one grammar: "0." cut short is refused
    if (!v) throw InputError(where + ": '" + excerpt(cell) + "' is not a finite number");
    return *v;
}

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
        while (!cell.empty() && (cell.back() == '\r' || cell.back() == ' ')) cell.pop_back();
        out.push_back(cell);
    }
    return out;
}

Grid readGrid(const std::filesystem::path& path, bool numeric_columns) {
    std::istringstream in(readInputFile(path, "the table file"));
    Grid g;
    std::string line;
    int n = 0;
    while (std::getline(in, line)) {
        ++n;
        if (line.empty() || line[0] == '#' || line == "\r") continue;
        const auto cells = splitCsv(line);
        const std::string where = path.string() + ": line " + std::to_string(n);
        if (g.header.empty()) {
            g.header = cells;
            if (cells.size() < 2) throw InputError(where + ": the header needs at least two columns");
            if (!numeric_columns) continue;
            for (size_t j = 1; j < cells.size(); ++j) {
                const auto eq = cells[j].find('=');
                if (eq == std::string::npos) throw InputError(where + ": header cell '" + cells[j] + "' has no '=value'");
                g.cols.push_back(parseCell(cells[j].substr(eq + 1), where));
            }
            continue;
        }
        if (cells.size() != g.header.size())
            throw InputError(where + ": " + std::to_string(cells.size()) + " cells, the header has " +
                             std::to_string(g.header.size()));
        g.rows.push_back(parseCell(cells[0], where));
        for (size_t j = 1; j < cells.size(); ++j) g.values.push_back(parseCell(cells[j], where));
    }
    if (g.rows.size() < 2) throw InputError(path.string() + ": fewer than two data rows");
    return g;
}

std::vector<double> toRad(std::vector<double> v) {
    for (double& x : v) x /= kDegPerRad;
    return v;
}

std::shared_ptr<const Table> makeTable(const std::filesystem::path& path, const std::string& name,
                                       std::vector<TableAxis> axes, std::vector<double> values, Interpolation ip) {
    try {
        return std::make_shared<const Table>(name, std::move(axes), std::move(values), ip);
    } catch (const InputError& e) {
        throw InputError(path.string() + ": " + e.what());
    }
}

std::shared_ptr<const Table> table2(const std::filesystem::path& path, const std::string& name,
                                    const std::string& col_var, Interpolation ip) {
    Grid g = readGrid(path, true);
    std::vector<TableAxis> axes{{"alpha", toRad(g.rows)}, {col_var, toRad(g.cols)}};
    return makeTable(path, name, std::move(axes), std::move(g.values), ip);
}

}  // namespace

F16Tables readF16Tables(const std::filesystem::path& dir, const F16TableFiles& f, Interpolation ip) {
    F16Tables t;
    t.cx0 = table2(dir / f.cx0, "CX0", "delta_e", ip);
    t.cm0 = table2(dir / f.cm0, "CM0", "delta_e", ip);
    t.cl0 = table2(dir / f.cl0, "CL0", "beta", ip);
    t.cn0 = table2(dir / f.cn0, "CN0", "beta", ip);
    t.dlda = table2(dir / f.dlda, "DLDA", "beta", ip);
    t.dldr = table2(dir / f.dldr, "DLDR", "beta", ip);
    t.dnda = table2(dir / f.dnda, "DNDA", "beta", ip);
    t.dndr = table2(dir / f.dndr, "DNDR", "beta", ip);
    for (const auto* key : {&t.cl0, &t.cn0})
        if ((*key)->axis(1).nodes.front() != 0.0)
            throw InputError((dir / (key == &t.cl0 ? f.cl0 : f.cn0)).string() + ": the |beta| axis must start at 0");
    {
        const auto path = dir / f.cz0;
        Grid g = readGrid(path, false);
        if (g.header.size() != 2) throw InputError(path.string() + ": line 1: expected two columns (alpha, CZ0)");
        t.cz0 = makeTable(path, "CZ0", {{"alpha", toRad(g.rows)}}, std::move(g.values), ip);
    }
    const auto path = dir / f.damping;
    Grid g = readGrid(path, false);
    static const char* names[kF16DampingCount] = {"CXq", "CYr", "CYp", "CZq", "Clr", "Clp", "Cmq", "Cnr", "Cnp"};
    for (int k = 0; k < kF16DampingCount; ++k) {
        size_t col = 0;
        for (size_t j = 1; j < g.header.size(); ++j)
            if (g.header[j] == names[k]) col = j;
        if (col == 0) throw InputError(path.string() + ": line 1: no column '" + names[k] + "'");
        std::vector<double> v;
        const size_t w = g.header.size() - 1;
        for (size_t i = 0; i < g.rows.size(); ++i) v.push_back(g.values[i * w + col - 1]);
        t.damping[static_cast<size_t>(k)] = makeTable(path, names[k], {{"alpha", toRad(g.rows)}}, std::move(v), ip);
    }
    return t;
}

void registerF16Aerodynamics() {
    static std::once_flag once;
    std::call_once(once, [] {
        registerAerodynamicsModel(kF16AerodynamicsModel, [](const nlohmann::json& aero,
                                                           const AerodynamicsParseContext& c) {
            const JsonReader& r = c.reader;
            const std::string path = "/aerodynamics";
            r.checkKeys(aero, path, {"model", "interpolation", "xcg", "xcg_ref", "tables"});
            Interpolation ip = Interpolation::Linear;  // NASA DAVE-ML / the book interpolate linearly
            if (auto s = r.optionalString(aero, path, "interpolation")) {
                const auto parsed = parseInterpolation(*s);
                if (!parsed) r.fail(path + "/interpolation", "'" + *s + "' is not linear, spline or monotone");
                ip = *parsed;
            }
            if (c.options.interpolation) ip = *c.options.interpolation;
            const double xcg = r.optionalNumber(aero, path, "xcg").value_or(0.35);
            const double xref = r.optionalNumber(aero, path, "xcg_ref").value_or(0.35);
            if (xcg < 0.0 || xcg > 1.0) r.fail(path + "/xcg", "must be a fraction of cbar in [0, 1]");
            if (xref < 0.0 || xref > 1.0) r.fail(path + "/xcg_ref", "must be a fraction of cbar in [0, 1]");
            F16TableFiles files;
            if (const nlohmann::json* t = r.optionalMember(aero, "tables")) {
                const std::string tp = path + "/tables";
                r.checkKeys(*t, tp, {"CX0", "CM0", "CZ0", "CL0", "CN0", "DLDA", "DLDR", "DNDA", "DNDR", "damping"});
                auto set = [&](const char* key, std::string& file) {
                    if (!r.optionalMember(*t, key)) return;
                    file = r.string(*t, tp, key);
                    // Checked here so a path leaving the model's folder names its key.
                    modelRelativePath(c.base_dir, file, r.file() + ": " + tp + "/" + key);
                };
                set("CX0", files.cx0), set("CM0", files.cm0), set("CZ0", files.cz0), set("CL0", files.cl0);
                set("CN0", files.cn0), set("DLDA", files.dlda), set("DLDR", files.dldr), set("DNDA", files.dnda);
                set("DNDR", files.dndr), set("damping", files.damping);
            }
            return std::shared_ptr<const AerodynamicModel>(
                std::make_shared<F16Aerodynamics>(readF16Tables(c.base_dir, files, ip), xcg, xref));
        });
    });
}

// ---- engine (Stevens & Lewis TGEAR, THRUST) ----

F16Engine::F16Engine(const std::filesystem::path& dir) {
    const char* files[3] = {"thrust_idle_lbf.csv", "thrust_mil_lbf.csv", "thrust_max_lbf.csv"};
    for (int k = 0; k < 3; ++k) {
        const auto path = dir / files[k];
        const Grid g = readGrid(path, true);
        bool ok = g.rows.size() == 6 && g.cols.size() == 6;
        for (size_t i = 0; ok && i < 6; ++i)
            ok = std::abs(g.rows[i] - 10000.0 * static_cast<double>(i)) < 1e-9 &&
                 std::abs(g.cols[i] - 0.2 * static_cast<double>(i)) < 1e-9;
        if (!ok) throw InputError(path.string() + ": expected altitudes 0..50000 ft step 10000 and Mach 0..1 step 0.2");
        for (size_t j = 0; j < 36; ++j) data_[static_cast<size_t>(k)][j] = g.values[j];
    }
}

double F16Engine::powerCommand(double throttle) {
    return throttle <= 0.77 ? 64.94 * throttle : 217.38 * throttle - 117.38;
}

double F16Engine::table(int k, double h_ft, double mach) const {
    const double h = 1e-4 * h_ft, rm = 5.0 * mach;
    // Index held in the table (and at 0 below it), fraction free: the book's extrapolation.
    const int i = std::clamp(static_cast<int>(std::floor(h)), 0, 4);
    const int m = std::clamp(static_cast<int>(std::floor(rm)), 0, 4);
    const double dh = h - i, dm = rm - m;
    const auto& b = data_[static_cast<size_t>(k)];
    auto at = [&](int ii, int mm) { return b[static_cast<size_t>(ii * 6 + mm)]; };
    const double s = at(i, m) * (1.0 - dh) + at(i + 1, m) * dh;
    const double t = at(i, m + 1) * (1.0 - dh) + at(i + 1, m + 1) * dh;
    return s + (t - s) * dm;
}

double F16Engine::thrust_lbf(double power, double h_ft, double mach) const {
    const double tmil = table(1, h_ft, mach);
    if (power < 50.0) {
        const double tidle = table(0, h_ft, mach);
        return tidle + (tmil - tidle) * power * 0.02;
    }
    const double tmax = table(2, h_ft, mach);
    return tmil + (tmax - tmil) * (power - 50.0) * 0.02;
}

double F16Engine::throttleForThrust(double T_lbf, double h_ft, double mach) const {
    double lo = 0.0, hi = 1.0;
    const double flo = thrustAtThrottle_lbf(lo, h_ft, mach) - T_lbf, fhi = thrustAtThrottle_lbf(hi, h_ft, mach) - T_lbf;
    if (!std::isfinite(T_lbf) || flo > 0.0 || fhi < 0.0) return std::nan("");
    for (int it = 0; it < 100 && hi - lo > 1e-14; ++it) {
        const double mid = 0.5 * (lo + hi);
        (thrustAtThrottle_lbf(mid, h_ft, mach) < T_lbf ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

// ---- atmosphere (Stevens & Lewis ADC) ----

double StevensLewisAtmosphere::density_kgpm3(double h_m) const {
    constexpr double kSlugFt3 = 14.5939029372 / (0.3048 * 0.3048 * 0.3048);
    const double tfac = std::max(1.0 - 0.703e-5 * (h_m / 0.3048), 0.0);
    return 2.377e-3 * std::pow(tfac, 4.14) * kSlugFt3;
}

double StevensLewisAtmosphere::speedOfSound_fps(double h_ft) {
    const double tfac = 1.0 - 0.703e-5 * h_ft;
    const double T = h_ft >= 35000.0 ? 390.0 : 519.0 * tfac;
    return std::sqrt(1.4 * 1716.3 * T);
}

EvaluationFlags StevensLewisAtmosphere::flags(double h_m) const {
    EvaluationFlags f;
    if (1.0 - 0.703e-5 * (h_m / 0.3048) <= 0.0) {
        f.outside_table = true;
        f.detail = "Stevens-Lewis atmosphere: h beyond 142,248 ft (density held at 0)";
    }
    return f;
}

}  // namespace spinscape::core
