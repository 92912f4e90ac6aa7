#include "spinscape/core/io/ResultSelector.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <limits>
#include <optional>
#include <sstream>

#include "spinscape/core/Error.h"

namespace spinscape::core {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Selector {
    std::optional<int> scope;                          ///< branch=K
    std::string type;                                  ///< LP, HB, ... ("" none)
    std::optional<long> order;                         ///< HB2 -> 2 (1-based)
    std::optional<long> index;                         ///< N
    std::optional<long> point;                         ///< point=N
    int end = 0;                                       ///< -1 start, +1 end
    std::vector<std::pair<std::string, double>> near;  ///< NAME=VALUE terms
};

std::optional<long> wholeNumber(const std::string& s) {
    long v = 0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || s.empty()) return std::nullopt;
    return v;
}

std::optional<double> realNumber(const std::string& s) {
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || ptr != s.data() + s.size() || s.empty() || !std::isfinite(v))
        return std::nullopt;
    return v;
}

bool isName(const std::string& s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
    }) && !std::isdigit(static_cast<unsigned char>(s[0]));
}

Selector parseSelector(const std::string& text, const std::string& what) {
    Selector s;
    const auto fail = [&](const std::string& term, const std::string& why) {
        throw InputError(what + ": '" + term + "' " + why +
                         " (selectors: N, LP, HB2, point=N, start, end, branch=K, NAME=VALUE; "
                         "see docs/pipeline.md)");
    };
    std::stringstream in(text);
    std::string term;
    while (std::getline(in, term, ',')) {
        if (term.empty()) continue;
        const auto eq = term.find('=');
        if (eq != std::string::npos) {
            const std::string name = term.substr(0, eq), value = term.substr(eq + 1);
            if (name == "branch" || name == "curve" || name == "point") {
                const auto n = wholeNumber(value);
                if (!n) fail(term, "needs a whole number");
                if (name == "point")
                    s.point = *n;
                else if (*n < 0)
                    fail(term, "must be >= 0");
                else
                    s.scope = static_cast<int>(*n);
            } else {
                const auto v = realNumber(value);
                if (!isName(name) || !v) fail(term, "is not NAME=VALUE with a number");
                s.near.emplace_back(name, *v);
            }
        } else if (term == "end" || term == "start") {
            s.end = term == "end" ? 1 : -1;
        } else if (const auto n = wholeNumber(term)) {
            s.index = *n;
        } else {
            std::size_t k = 0;
            while (k < term.size() && std::isalpha(static_cast<unsigned char>(term[k]))) ++k;
            if (k == 0 || !s.type.empty()) fail(term, "is not a selector term");
            s.type = term.substr(0, k);
            if (k < term.size()) {
                const auto n = wholeNumber(term.substr(k));
                if (!n || *n < 1) fail(term, "needs a 1-based order after the label (e.g. HB2)");
                s.order = *n;
            }
        }
    }
    const int pickers = s.index.has_value() + s.point.has_value() + (s.end != 0) + !s.near.empty() +
                        s.order.has_value();
    if (pickers > 1)
        fail(text, "names more than one point (combine branch=K or a label with one of them)");
    if (s.point && !s.type.empty()) fail(text, "point=N counts all points: drop the label");
    return s;
}

/// Element k of n (negative from the end) or InputError listing n.
std::size_t at(long k, std::size_t n, const std::string& what, const std::string& of) {
    const long i = k < 0 ? static_cast<long>(n) + k : k;
    if (i < 0 || static_cast<std::size_t>(i) >= n)
        throw InputError(what + ": index " + std::to_string(k) +
                         " is out of range: " + std::to_string(n) + " " + of +
                         (n ? " (0.." + std::to_string(n - 1) + ", or -1 for the last)" : ""));
    return static_cast<std::size_t>(i);
}

/// The point in `system`: exact vectors when stored for it, else by name over the base.
SelectedPoint express(const ResultPoint& rp, const DynamicalSystem& system, const Vector& x0,
                      const Vector& p0, const std::string& what) {
    SelectedPoint s;
    s.where = rp.where;
    s.label = rp.label;
    s.time = rp.time;
    s.state = x0;
    s.parameters = p0;
    const bool exact = rp.hasVectors() && rp.system == system.name() &&
                       rp.state.size() == system.stateCount() &&
                       rp.parameters.size() == system.parameterCount();
    if (exact) {
        s.state = rp.state;
        s.parameters = rp.parameters;
        for (const auto& v : system.states()) s.from_file.push_back(v.name);
        for (const auto& v : system.parameters()) s.from_file.push_back(v.name);
    } else {
        for (const auto& [name, value] : rp.named) {
            if (const auto i = system.stateIndex(name)) {
                s.state[*i] = system.states()[static_cast<std::size_t>(*i)].fromDisplay(value);
            } else if (const auto k = system.parameterIndex(name)) {
                s.parameters[*k] =
                    system.parameters()[static_cast<std::size_t>(*k)].fromDisplay(value);
            } else {
                continue;
            }
            s.from_file.push_back(name);
        }
    }
    if (s.from_file.empty())
        throw InputError(what + ": " + rp.where + " gives no state or parameter of " +
                         system.name() +
                         (rp.hasVectors() ? " (its vectors belong to " + rp.system + ")" : ""));
    if (!s.state.allFinite() || !s.parameters.allFinite())
        throw InputError(what + ": " + rp.where + " has non-finite values");
    return s;
}

/// NAME's display value at a point: its named value, the expressed state/parameter, or t.
double valueOf(const ResultPoint& rp, const std::string& name, const DynamicalSystem& system,
               const Vector& x0, const Vector& p0) {
    if (name == "t" && !std::isnan(rp.time)) return rp.time;
    const double named = rp.namedValue(name);
    if (!std::isnan(named)) return named;
    const auto i = system.stateIndex(name);
    const auto k = system.parameterIndex(name);
    if (!i && !k) return kNaN;
    try {
        const SelectedPoint s = express(rp, system, x0, p0, "");
        return i ? system.states()[static_cast<std::size_t>(*i)].toDisplay(s.state[*i])
                 : system.parameters()[static_cast<std::size_t>(*k)].toDisplay(s.parameters[*k]);
    } catch (const InputError&) {
        return kNaN;
    }
}

std::string labelsOf(const std::vector<const ResultPoint*>& specials) {
    std::vector<std::string> seen;
    for (const auto* p : specials)
        if (std::find(seen.begin(), seen.end(), p->label) == seen.end()) seen.push_back(p->label);
    std::string out;
    for (const auto& l : seen) out += (out.empty() ? "" : ", ") + l;
    return out.empty() ? "none" : out;
}

const ResultPoint& nearest(const std::vector<const ResultPoint*>& candidates, const Selector& s,
                           const DynamicalSystem& system, const Vector& x0, const Vector& p0,
                           const std::string& what) {
    const ResultPoint* best = nullptr;
    double best_d = std::numeric_limits<double>::infinity();
    for (const ResultPoint* c : candidates) {
        double d = 0.0;
        for (const auto& [name, target] : s.near) {
            const double v = valueOf(*c, name, system, x0, p0);
            d += (v - target) * (v - target);
        }
        if (d < best_d) {  // NaN (a point without NAME) never wins
            best_d = d;
            best = c;
        }
    }
    if (!best)
        throw InputError(what + ": no point of the file has " + s.near.front().first +
                         " (a parameter, state or column of the result)");
    return *best;
}

const ResultPoint& choose(const ResultFile& f, const Selector& s, const DynamicalSystem& system,
                          const Vector& x0, const Vector& p0, const std::string& what) {
    if (s.scope && static_cast<std::size_t>(*s.scope) >= f.groups.size())
        throw InputError(what + ": branch=" + std::to_string(*s.scope) +
                         " is out of range: the file has " + std::to_string(f.groups.size()) +
                         " branches/curves/groups");
    std::vector<const ResultPoint*> points, specials;
    for (std::size_t g = 0; g < f.groups.size(); ++g)
        if (!s.scope || static_cast<int>(g) == *s.scope)
            for (const auto& p : f.groups[g]) points.push_back(&p);
    for (const auto& p : f.special)
        if (!s.scope || p.group == *s.scope) specials.push_back(&p);
    if (!s.type.empty()) {
        std::vector<const ResultPoint*> typed;
        for (const auto* p : specials)
            if (p->label == s.type) typed.push_back(p);
        if (typed.empty())
            throw InputError(what + ": no " + s.type +
                             " point in the file (its labels: " + labelsOf(specials) + ")");
        if (s.order) return *typed[at(*s.order - 1, typed.size(), what, s.type + " points")];
        if (s.index) return *typed[at(*s.index, typed.size(), what, s.type + " points")];
        if (s.end) return s.end > 0 ? *typed.back() : *typed.front();
        if (!s.near.empty()) return nearest(typed, s, system, x0, p0, what);
        return *typed.front();
    }
    if (s.point) return *points[at(*s.point, points.size(), what, "points")];
    if (s.end) {
        if (points.empty()) throw InputError(what + ": the file has no points");
        return s.end > 0 ? *points.back() : *points.front();
    }
    if (!s.near.empty()) {
        std::vector<const ResultPoint*> all = points;
        all.insert(all.end(), specials.begin(), specials.end());
        return nearest(all, s, system, x0, p0, what);
    }
    // N (or no selector): special points of a continuation result, otherwise the points.
    const bool by_special = f.kind == "continuation";
    const auto& list = by_special ? specials : points;
    const long default_index = (f.kind == "history" || f.kind == "events") ? -1 : 0;
    return *list[at(s.index.value_or(default_index), list.size(), what,
                    by_special ? "special points" : "points")];
}

}  // namespace

ResultReference splitResultReference(const std::string& text) {
    const auto first = text.find_first_not_of(" \t\n");
    if (first != std::string::npos && text[first] == '{') return {text, "", true};
    const auto hash = text.rfind('#');
    if (hash == std::string::npos) return {text, "", false};
    return {text.substr(0, hash), text.substr(hash + 1), false};
}

std::string SelectedPoint::describe() const {
    std::string out = source + (selector.empty() ? "" : "#" + selector) + " (" +
                      (where.empty() ? "state" : where);
    if (!label.empty()) out += ", " + label;
    if (!std::isnan(time)) {
        std::ostringstream t;
        t << ", t = " << time << " s";
        out += t.str();
    }
    return out + ")";
}

SelectedPoint selectPoint(const ResultFile& file, const std::string& selector,
                          const DynamicalSystem& system, const Vector& x0, const Vector& p0) {
    const std::string what = file.source + (selector.empty() ? "" : "#" + selector);
    const Selector s = parseSelector(selector, what);
    SelectedPoint out = express(choose(file, s, system, x0, p0, what), system, x0, p0, what);
    out.source = file.source;
    out.selector = selector;
    out.kind = file.kind;
    return out;
}

SelectedPoint selectResultPoint(const std::string& reference, const DynamicalSystem& system,
                                const Vector& x0, const Vector& p0) {
    const ResultReference r = splitResultReference(reference);
    if (r.inline_json) {
        nlohmann::json j;
        try {
            j = nlohmann::json::parse(r.file);
        } catch (const nlohmann::json::exception& e) {
            throw InputError("inline JSON: malformed: " + std::string(e.what()));
        }
        return selectPoint(resultFromJson(j, "inline JSON"), "", system, x0, p0);
    }
    if (r.file.empty()) throw InputError("'" + reference + "': no file before '#'");
    return selectPoint(readResultFile(r.file), r.selector, system, x0, p0);
}

bool looksLikeResultReference(const std::string& text) {
    const ResultReference r = splitResultReference(text);
    if (r.inline_json || text.find('#') != std::string::npos) return true;
    const auto ends = [&](const char* e) { return text.size() > 4 && text.ends_with(e); };
    std::error_code ec;
    return ends(".json") || ends(".csv") || std::filesystem::is_regular_file(text, ec);
}

}  // namespace spinscape::core
