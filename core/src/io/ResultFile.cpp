#include "spinscape/core/io/ResultFile.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/CsvTable.h"
#include "spinscape/core/simulation/JsonCursor.h"

namespace spinscape::core {

using nlohmann::json;

double ResultPoint::namedValue(const std::string& name) const {
    for (const auto& [n, v] : named)
        if (n == name) return v;
    return std::numeric_limits<double>::quiet_NaN();
}

std::vector<const ResultPoint*> ResultFile::points() const {
    std::vector<const ResultPoint*> out;
    for (const auto& g : groups)
        for (const auto& p : g) out.push_back(&p);
    return out;
}

namespace {

/// "alpha[deg]" -> "alpha".
std::string bareName(const std::string& header) {
    return header.substr(0, header.find('['));
}

/// Appends the numbers of a {"name[unit]": value} object (nulls skipped).
void addNamed(const json& object, ResultPoint& p, const std::string& where) {
    if (!object.is_object()) throw InputError(where + ": expected an object of name: value");
    for (const auto& [key, value] : object.items()) {
        if (value.is_null()) continue;
        if (!value.is_number()) throw InputError(where + "/" + key + ": not a number");
        const std::string name = bareName(key);
        if (std::isnan(p.namedValue(name))) p.named.emplace_back(name, value.get<double>());
    }
}

// null (how ResultIO writes a non-finite value) reads as NaN; selection refuses NaN points.
ResultPoint makePoint(std::string label, std::string where, std::string system = {}) {
    ResultPoint p;
    p.label = std::move(label);
    p.where = std::move(where);
    p.system = std::move(system);
    return p;
}

Vector numbers(const json& a, const std::string& where) {
    if (!a.is_array()) throw InputError(where + ": expected an array of numbers");
    Vector v(static_cast<Eigen::Index>(a.size()));
    for (std::size_t i = 0; i < a.size(); ++i) {
        if (!a[i].is_number() && !a[i].is_null())
            throw InputError(where + "/" + std::to_string(i) + ": not a number");
        v[static_cast<Eigen::Index>(i)] =
            a[i].is_null() ? std::numeric_limits<double>::quiet_NaN() : a[i].get<double>();
    }
    return v;
}

// A CSV cell as a number, or NaN when it is empty or text (e.g. the stability label).
double cellNumber(const std::string& cell) {
    if (cell.empty()) return std::numeric_limits<double>::quiet_NaN();
    char* end = nullptr;
    const double v = std::strtod(cell.c_str(), &end);
    return end == cell.c_str() + cell.size() ? v : std::numeric_limits<double>::quiet_NaN();
}

Eigen::Index checkedIndex(const json& j, std::size_t size, const std::string& where) {
    if (!j.is_number_integer() || j.get<long long>() < 0 || j.get<std::size_t>() >= size)
        throw InputError(where + ": not an index of the parameters");
    return j.get<Eigen::Index>();
}

// Continuation/curve JSON (ResultIO.h): exact vectors, named display values for specials.
void readContinuation(const json& j, ResultFile& r) {
    r.kind = "continuation";
    const std::string system = j.value("system", std::string());
    const json empty = json::array();
    const json& sps = j.contains("special_points") ? j["special_points"] : empty;
    for (std::size_t i = 0; i < sps.size(); ++i) {
        const std::string where = "/special_points/" + std::to_string(i);
        const json& s = sps[i];
        ResultPoint p = makePoint(s.value("type", std::string()), where, system);
        p.state = numbers(s.value("state", json()), r.source + ": " + where + "/state");
        p.parameters =
            numbers(s.value("parameters", json()), r.source + ": " + where + "/parameters");
        if (s.contains("state_display")) addNamed(s["state_display"], p, r.source + ": " + where);
        if (s.contains("parameters_display"))
            addNamed(s["parameters_display"], p, r.source + ": " + where);
        r.special.push_back(std::move(p));
    }
    // /special_points lists each branch's, then each curve's special points in order.
    std::size_t next = 0;
    int group = 0;
    for (const char* list : {"branches", "curves"})
        for (const auto& g : j.value(list, json::array())) {
            const std::size_t n =
                g.is_object() ? g.value("special_points", json::array()).size() : 0;
            for (std::size_t k = 0; k < n && next < r.special.size(); ++k)
                r.special[next++].group = group;
            ++group;
        }
    for (const char* list : {"branches", "curves"}) {
        const json& groups = j.contains(list) ? j[list] : empty;
        for (std::size_t b = 0; b < groups.size(); ++b) {
            const std::string at = std::string("/") + list + "/" + std::to_string(b);
            const json& g = groups[b];
            const Vector base =
                numbers(g.value("parameters", json()), r.source + ": " + at + "/parameters");
            const auto n = static_cast<std::size_t>(base.size());
            std::vector<Eigen::Index> free;
            if (g.contains("free_parameter_index"))
                free.push_back(checkedIndex(g["free_parameter_index"], n, r.source + ": " + at));
            for (const auto& k : g.value("free_parameter_indices", json::array()))
                free.push_back(checkedIndex(k, n, r.source + ": " + at));
            std::vector<ResultPoint> points;
            const json& pts = g.value("points", json::array());
            for (std::size_t i = 0; i < pts.size(); ++i) {
                const std::string where = at + "/points/" + std::to_string(i);
                ResultPoint p = makePoint("", where, g.value("system", system));
                p.parameters = base;
                p.state =
                    numbers(pts[i].value("state", json()), r.source + ": " + where + "/state");
                // A branch point stores its free parameter, a curve point its two.
                const json values = pts[i].contains("parameters")
                                        ? pts[i]["parameters"]
                                        : json::array({pts[i].value("parameter", json())});
                const Vector v = numbers(values, r.source + ": " + where + "/parameter");
                if (static_cast<std::size_t>(v.size()) != free.size())
                    throw InputError(r.source + ": " + where +
                                     ": parameters do not match free_parameter");
                for (std::size_t k = 0; k < free.size(); ++k)
                    p.parameters[free[k]] = v[static_cast<Eigen::Index>(k)];
                points.push_back(std::move(p));
            }
            r.groups.push_back(std::move(points));
        }
    }
}

ResultPoint namedPoint(const json& j, const std::string& where, const std::string& source) {
    ResultPoint p = makePoint("", where);
    if (j.contains("state")) addNamed(j["state"], p, source + ": " + where + "/state");
    if (j.contains("parameters"))
        addNamed(j["parameters"], p, source + ": " + where + "/parameters");
    return p;
}

// simulate --events: the initial and final states (with the run's parameters) and the events.
void readEvents(const json& j, ResultFile& r) {
    r.kind = "events";
    const json& run = j.value("run", json::object());
    const json params = run.value("parameters", json::object());
    ResultPoint first = makePoint("", "/run/initial_state");
    addNamed(run.value("initial_state", json::object()), first, r.source + ": /run/initial_state");
    addNamed(params, first, r.source + ": /run/parameters");
    first.time = 0.0;
    std::vector<ResultPoint> group{first};
    if (j.contains("final")) {
        ResultPoint last = makePoint("", "/final");
        addNamed(j["final"], last, r.source + ": /final");
        addNamed(params, last, r.source + ": /run/parameters");
        last.time = j.value("t_end_s", std::numeric_limits<double>::quiet_NaN());
        group.push_back(std::move(last));
    }
    r.groups.push_back(std::move(group));
    const json& events = j.value("events", json::array());
    for (std::size_t i = 0; i < events.size(); ++i) {
        const std::string where = "/events/" + std::to_string(i);
        ResultPoint e = makePoint(events[i].value("type", std::string()), where);
        addNamed(events[i].value("state", json::object()), e, r.source + ": " + where + "/state");
        addNamed(params, e, r.source + ": /run/parameters");
        e.time = events[i].value("t_s", std::numeric_limits<double>::quiet_NaN());
        r.special.push_back(std::move(e));
    }
}

bool flatNumbers(const json& j) {
    if (!j.is_object() || j.empty()) return false;
    for (const auto& [k, v] : j.items())
        if (!v.is_number()) return false;
    return true;
}

ResultFile readCsvResult(const std::string& path) {
    const CsvTable t = readCsv(path);
    ResultFile r;
    r.source = path;
    const auto branch = t.find("branch"), index = t.find("index"), special = t.find("special");
    r.kind = t.header.empty() || t.header[0] != "t[s]" ? "table" : "history";
    std::vector<std::vector<double>> columns(t.header.size());
    for (std::size_t c = 0; c < t.header.size(); ++c)
        for (const auto& row : t.rows) columns[c].push_back(cellNumber(row[c]));
    // Branch tables list a located special point either as its own row (a repeated index)
    // or in the row of its point; both are read as one special point.
    std::set<std::pair<long, long>> regular;
    if (branch && index && special)
        for (std::size_t i = 0; i < t.rows.size(); ++i)
            if (t.rows[i][*special].empty())
                regular.insert({std::lround(columns[*branch][i]), std::lround(columns[*index][i])});
    for (std::size_t i = 0; i < t.rows.size(); ++i) {
        ResultPoint p =
            makePoint("", "row " + std::to_string(i) + " (line " + std::to_string(i + 2) + ")");
        for (std::size_t c = 0; c < t.header.size(); ++c)
            if (c != special && !std::isnan(columns[c][i]))
                p.named.emplace_back(bareName(t.header[c]), columns[c][i]);
        if (r.kind == "history") p.time = columns[0][i];
        const std::size_t g =
            branch ? static_cast<std::size_t>(std::max(0L, std::lround(columns[*branch][i]))) : 0;
        const bool is_special = special && !t.rows[i][*special].empty();
        const bool duplicate =
            is_special && index &&
            regular.count({static_cast<long>(g), std::lround(columns[*index][i])});
        if (is_special) {
            ResultPoint s = p;
            s.label = t.rows[i][*special];
            s.group = static_cast<int>(g);
            r.special.push_back(std::move(s));
        }
        if (duplicate) continue;
        if (r.groups.size() <= g) r.groups.resize(g + 1);
        r.groups[g].push_back(std::move(p));
    }
    return r;
}

}  // namespace

ResultFile resultFromJson(const json& j, const std::string& source) {
    ResultFile r;
    r.source = source;
    if (!j.is_object()) throw InputError(source + ": expected a JSON object (a Spinscape result)");
    if (j.contains("run") && j["run"].is_object()) r.run = j["run"];
    if (j.contains("special_points") || j.contains("branches") || j.contains("curves")) {
        readContinuation(j, r);
    } else if (j.value("format", std::string()) == "spinscape-simulation-events") {
        readEvents(j, r);
    } else if (j.contains("result") && j["result"].is_object()) {
        r.kind = "trim";
        r.groups.push_back({namedPoint(j["result"], "/result", source)});
    } else if (j.contains("equilibria") && j["equilibria"].is_array()) {
        r.kind = "equilibria";
        r.groups.emplace_back();
        for (std::size_t i = 0; i < j["equilibria"].size(); ++i)
            r.groups[0].push_back(
                namedPoint(j["equilibria"][i], "/equilibria/" + std::to_string(i), source));
    } else if (j.contains("state") && j["state"].is_object()) {
        r.kind = "state";
        r.groups.push_back({namedPoint(j, "", source)});
    } else if (flatNumbers(j)) {
        r.kind = "state";
        r.groups.push_back({namedPoint(json{{"state", j}}, "", source)});
    } else {
        throw InputError(source +
                         ": not a Spinscape result (trim, continue, curve, simulate --events) "
                         "nor a {\"state\": {name: value}} object");
    }
    return r;
}

ResultFile readResultFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path + ": cannot open file");
    char first = 0;
    while (in.get(first) && std::isspace(static_cast<unsigned char>(first))) {
    }
    if (first == '{') return resultFromJson(readJsonFile(path), path);
    return readCsvResult(path);
}

}  // namespace spinscape::core
