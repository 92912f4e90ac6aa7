// The points of a result document written straight as text (issue 9 item 12: building them
// as JSON and walking that JSON again was a fifth of a scripted branch run). The text is
// exactly what documentText writes for toJson's points: keys in sorted order (nlohmann's
// std::map), one compact object per point on its own indented line.

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "spinscape/core/continuation/ResultIO.h"
#include "spinscape/core/io/JsonText.h"

namespace spinscape::core::continuation {

namespace {

void key(const char* name, std::string& out) {
    out += '"';
    out += name;
    out += "\":";
}

void vectorText(const Vector& v, std::string& out) {
    out += '[';
    for (Eigen::Index i = 0; i < v.size(); ++i) {
        if (i) out += ',';
        appendJsonNumber(v[i], out);
    }
    out += ']';
}

void integerMember(const char* name, int v, std::string& out) {
    key(name, out);
    out += std::to_string(v);
}

void stabilityText(const Stability& s, std::string& out) {
    out += '{';
    key("label", out);
    appendJsonString(s.label, out);
    out += ',';
    integerMember("n_critical_complex", s.n_critical_complex, out);
    out += ',';
    integerMember("n_critical_real", s.n_critical_real, out);
    out += ',';
    integerMember("n_unstable_complex", s.n_unstable_complex, out);
    out += ',';
    integerMember("n_unstable_real", s.n_unstable_real, out);
    out += '}';
}

void numberMember(const char* name, double v, std::string& out) {
    key(name, out);
    appendJsonNumber(v, out);
    out += ',';
}

/// The members both kinds of point end with (keys sorted, as the DOM writes them), and the
/// point's closing brace.
void stabilityAndStateText(const Stability& stability, const Vector& state, std::string& out) {
    key("stability", out);
    stabilityText(stability, out);
    out += ',';
    key("state", out);
    vectorText(state, out);
    out += '}';
}

void pointText(const BranchPoint& p, std::string& out) {
    out += '{';
    numberMember("arclength", p.arclength, out);
    integerMember("continuation_variable", p.continuation_variable, out);
    out += ',';
    if (p.eigenvalues.size() > 0) {
        key("eigenvalues", out);
        out += '[';
        for (Eigen::Index i = 0; i < p.eigenvalues.size(); ++i) {
            if (i) out += ',';
            out += '[';
            appendJsonNumber(p.eigenvalues[i].real(), out);
            out += ',';
            appendJsonNumber(p.eigenvalues[i].imag(), out);
            out += ']';
        }
        out += "],";
    }
    integerMember("newton_iterations", p.newton_iterations, out);
    out += ',';
    numberMember("parameter", p.parameter, out);
    stabilityAndStateText(p.stability, p.state, out);
}

void pointText(const CurvePoint& p, std::string& out) {
    out += '{';
    numberMember("arclength", p.arclength, out);
    numberMember("fold_coefficient", p.fold_coefficient, out);
    numberMember("frequency", p.frequency, out);
    numberMember("kappa", p.kappa, out);
    numberMember("lyapunov", p.lyapunov, out);
    key("parameters", out);
    out += '[';
    appendJsonNumber(p.parameters[0], out);
    out += ',';
    appendJsonNumber(p.parameters[1], out);
    out += "],";
    stabilityAndStateText(p.stability, p.state, out);
}

/// An indented array at `depth` of compact point objects (depth + 1 >= expanded_levels).
template <typename Point>
std::string pointsText(const std::vector<Point>& points, int depth) {
    if (points.empty()) return "[]";
    std::string out = "[";
    out.reserve(points.size() * 320);
    for (std::size_t i = 0; i < points.size(); ++i) {
        if (i) out += ',';
        out += '\n';
        out.append(static_cast<std::size_t>(depth + 1), ' ');
        pointText(points[i], out);
    }
    out += '\n';
    out.append(static_cast<std::size_t>(depth), ' ');
    out += ']';
    return out;
}

template <typename Result>
void addPoints(const nlohmann::json& document, const char* list, const std::vector<Result>& results,
               PrerenderedValues& text) {
    const nlohmann::json& entries = document.at(list);
    if (entries.size() != results.size())
        throw std::logic_error(std::string("resultPointsText: the document's ") + list + " are not the results given");
    for (std::size_t i = 0; i < results.size(); ++i)
        text.emplace_back(&entries[i].at("points"), pointsText(results[i].points, 3));
}

}  // namespace

PrerenderedValues resultPointsText(const nlohmann::json& document, const std::vector<Branch>& branches,
                                   const std::vector<Curve>& curves) {
    // document > "branches" > branch > "points" is at depth 3: in documentText's default
    // layout (4 expanded levels) the array is indented and each point compact.
    PrerenderedValues text;
    addPoints(document, "branches", branches, text);
    addPoints(document, "curves", curves, text);
    return text;
}

}  // namespace spinscape::core::continuation
