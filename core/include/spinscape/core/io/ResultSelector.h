#pragma once
// The one selector grammar of every start option (--start, simulate --init, curve --from,
// basin --equilibrium, cycles --from): FILE[#SELECTOR] names one point of a result file
// (ResultFile.h). The grammar, documented in docs/pipeline.md, is a comma-separated list of
//   N | -N            the N-th special point of a continuation/curve result, else the N-th
//                     point (0-based; negative counts from the end: -1 is the last)
//   LP, HB2, EP ...   a type alone (its first point) or with its 1-based order (AUTO's HB2)
//   point=N           the N-th point of the branches/curves/rows (any point, not only special)
//   start | end       the first | last point (histories: t = 0 | the end of the run)
//   branch=K          only branch (or curve, or group) K, 0-based: combines with the above
//   NAME=VALUE        the point nearest VALUE (display units) of NAME: a parameter, a state,
//                     a column, or t (histories); several terms: the nearest in their
//                     Euclidean distance (display units weigh the same, as --scaling display)
// No selector: a continuation result's special point 0, a history's end, else the first point.

#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/io/ResultFile.h"

namespace spinscape::core {

/// "FILE#SELECTOR" split at its last '#' ("" when none); inline JSON ('{' first) keeps all.
struct ResultReference {
    std::string file;      ///< path, or the JSON text when `inline_json`
    std::string selector;  ///< "" when none
    bool inline_json = false;
};
ResultReference splitResultReference(const std::string& text);

/// The chosen point expressed in a system.
struct SelectedPoint {
    std::string source, selector;  ///< file (as given) and selector text
    std::string kind;              ///< the file's kind (ResultFile::kind)
    std::string where;             ///< the point in the file, e.g. "/special_points/4"
    std::string label;             ///< its special-point or event type, "" for others
    double time = 0.0;             ///< histories: t [s] of the row (NaN otherwise)
    Vector state, parameters;      ///< internal units; what the point does not give keeps the base
    std::vector<std::string> from_file;  ///< names of the states and parameters it gave
    std::string describe() const;        ///< "t.json#HB1 (/special_points/2, HB)"
};

/// The point `selector` names in `file`, in `system` (exact vectors when the file stores them
/// for this system, else by variable name). Throws InputError "SOURCE#SELECTOR: reason"
/// (unknown term, index out of range listing the count, no such label listing the labels).
SelectedPoint selectPoint(const ResultFile& file, const std::string& selector,
                          const DynamicalSystem& system, const Vector& base_state,
                          const Vector& base_parameters);

/// FILE[#SELECTOR] or inline JSON, read and selected in one call.
SelectedPoint selectResultPoint(const std::string& reference, const DynamicalSystem& system,
                                const Vector& base_state, const Vector& base_parameters);

/// True when text is meant as a result reference rather than a keyword: inline JSON, a '#',
/// a .json/.csv name or an existing file.
bool looksLikeResultReference(const std::string& text);

}  // namespace spinscape::core
