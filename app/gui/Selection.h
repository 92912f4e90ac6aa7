#pragma once
// The one selection every view shares (ParaView's selection, MatCont's current point): a
// point of a computation's result - a branch or curve point, or a special point. Views
// listen to changed() and draw their own highlight; any view may set it.

#include <Eigen/Core>
#include <QObject>
#include <optional>
#include <string>

#include "spinscape/core/study/Study.h"

namespace spinscape::app {

struct PointRef {
    int computation = -1;
    int branch = -1;        ///< branch index, or curve index when `curve`
    bool curve = false;
    int point = -1;         ///< point index (for a special point: the nearer bracket point)
    int special = -1;       ///< special point index, -1 for an ordinary point
    bool valid() const { return computation >= 0 && branch >= 0 && point >= 0; }
    bool operator==(const PointRef&) const = default;
};

/// The selected point's values, resolved against the study (internal units).
struct PointValues {
    const core::DynamicalSystem* system = nullptr;
    core::Vector state;
    core::Vector parameters;
    Eigen::VectorXcd eigenvalues;
    std::string stability;
    const core::continuation::SpecialPoint* special = nullptr;
    const core::continuation::Branch* branch = nullptr;  ///< set for branch points
    const core::continuation::Curve* curve = nullptr;    ///< set for curve points
    std::size_t point_count = 0;                           ///< of that branch or curve
};

/// nullopt when the reference no longer resolves (result replaced, index out of range).
std::optional<PointValues> resolvePoint(const core::study::Study& study, const PointRef& ref);

/// The point `delta` steps along the same branch or curve (clamped to its ends), as an
/// ordinary point.
PointRef steppedPoint(const core::study::Study& study, const PointRef& ref, int delta);
/// The next (delta > 0) or previous special point (EP excluded) of the same branch or curve;
/// ref unchanged if there is none in that direction.
PointRef steppedSpecialPoint(const core::study::Study& study, const PointRef& ref, int delta);

class Selection : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    const PointRef& current() const { return current_; }
    /// Emits changed() when the reference differs.
    void set(const PointRef& ref);
    void clear() { set(PointRef{}); }

signals:
    void changed();

private:
    PointRef current_;
};

}  // namespace spinscape::app
