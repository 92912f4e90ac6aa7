#pragma once
// Any result Spinscape writes, read back as a list of points so that it can start the next
// command (docs/pipeline.md): trim results (one or a multistart's equilibria), continuation
// and curve results (their special points and every point of every branch or curve),
// simulation histories (CSV) and events reports (JSON), the CSV tables of `continue` and
// `curve`, and plain {"state": {...}} files. Which point is meant is ResultSelector's job.

#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"

namespace spinscape::core {

/// One point of a result file, as the file stores it.
struct ResultPoint {
    std::string label;  ///< special-point type ("LP", "HB", ...) or event type; "" for others
    std::string where;  ///< "/special_points/3", "row 12 (line 14)": for messages and records
    /// Exact values in internal units, when the file stores vectors (continuation JSON);
    /// valid only for the system named `system`.
    std::string system;
    Vector state, parameters;
    /// Values by variable name (no unit) in display units, when the file names them
    /// (trim JSON, CSV columns, state files). Later duplicates of a name are ignored.
    std::vector<std::pair<std::string, double>> named;
    double time = std::numeric_limits<double>::quiet_NaN();  ///< histories: t [s]
    int group = -1;  ///< special points: the branch or curve (index into groups) they lie on

    bool hasVectors() const { return state.size() > 0; }
    /// A named value (display units), or NaN.
    double namedValue(const std::string& name) const;
};

/// The points of one result file.
struct ResultFile {
    std::string source;  ///< path as given, or "inline JSON"
    std::string
        kind;  ///< "trim", "equilibria", "continuation", "history", "events", "table", "state"
    nlohmann::json run;                ///< the file's "run" record (null when it has none)
    std::vector<ResultPoint> special;  ///< labelled points (special points, events)
    std::vector<std::vector<ResultPoint>> groups;  ///< branches, curves, history rows, equilibria
    /// Every regular point of the groups in order (the "points" a selector counts).
    std::vector<const ResultPoint*> points() const;
};

/// Reads a result by content: JSON (by its members) or CSV (by its header). Throws
/// InputError naming the file (and line or JSON path) when it is none of the above.
ResultFile readResultFile(const std::string& path);
/// The same for a JSON document already parsed (e.g. inline JSON on the command line).
ResultFile resultFromJson(const nlohmann::json& j, const std::string& source);

}  // namespace spinscape::core
