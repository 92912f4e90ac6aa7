#pragma once
// A DynamicalSystem closed with its ControlSchedule, actuators and auxiliary kinematics as one
// OdeRhs: z = [x (model states); a (actuator positions); k (auxiliary attitude/position,
// see FlightKinematics)]. Not thread-safe (it keeps a scratch parameter vector): make one per
// thread; the DynamicalSystem itself is shared.

#include <limits>
#include <string>
#include <vector>

#include "spinscape/core/DynamicalSystem.h"
#include "spinscape/core/simulation/ControlSchedule.h"
#include "spinscape/core/simulation/FlightKinematics.h"
#include "spinscape/core/simulation/OdeRhs.h"

namespace spinscape::core {

class ControlledSystem final : public OdeRhs {
public:
    /// parameters: the fixed values (internal units) of every parameter; channels override
    /// theirs. Throws InputError naming an unknown parameter or feedback quantity, or a
    /// channel given twice.
    /// reference_speed: see FlightKinematics (ALFLEX's fixed V).
    ControlledSystem(const DynamicalSystem& system, Vector parameters, ControlSchedule schedule,
                     double reference_speed = std::numeric_limits<double>::quiet_NaN());

    Eigen::Index dimension() const override { return n_ + nact_ + naux_; }
    void operator()(double t, ConstVectorRef z, VectorRef dz) const override;

    /// Until cleared (NaN), commands at exactly t = at use their left limit (the value just
    /// before a step input), so the integrator step that ends on a breakpoint does not see it.
    void setLeftLimit(double at) const { left_limit_at_ = at; }

    /// [x0; actuators at their t0 command; auxiliaries from the parameters].
    Vector initialState(double t0, const Vector& x0) const;

    /// Parameters in effect at (t, z) (actuator positions, or limited commands).
    void parametersAt(double t, ConstVectorRef z, VectorRef p) const;
    /// The limited commands of each channel at (t, z), before the actuators.
    void commandsAt(double t, ConstVectorRef z, VectorRef commands) const;
    /// Flight quantities and rates at (t, z); f is the model derivative (size stateCount()).
    void flightAt(ConstVectorRef z, ConstVectorRef f, FlightState& s, FlightRates& d) const;

    const DynamicalSystem& system() const { return system_; }
    const FlightKinematics& kinematics() const { return kinematics_; }
    const ControlSchedule& schedule() const { return schedule_; }
    const Vector& fixedParameters() const { return p0_; }
    Eigen::Index modelStateCount() const { return n_; }
    Eigen::Index actuatorCount() const { return nact_; }
    Eigen::Index auxiliaryCount() const { return naux_; }
    /// Parameter index driven by channel k.
    Eigen::Index channelParameter(size_t k) const { return channels_[k].parameter; }

private:
    enum class Source { FlightQuantity, State, Parameter };
    struct Ref {
        Source source = Source::State;
        int index = 0;  ///< state/parameter index, or FlightState field
    };
    struct Term {
        Ref of;
        bool scheduled = false;
        Ref by;
    };
    struct Channel {
        Eigen::Index parameter = 0;
        int actuator = -1;  ///< index into the actuator block, or -1
        double lo = 0, hi = 0;
        std::vector<Term> terms;
    };
    Ref resolve(const std::string& name, const std::string& where) const;
    double value(const Ref& ref, const double* x, const FlightState& s, const Vector& p) const;
    /// Builds p_ at (t, z) and the limited command of each channel into cmd (may be null).
    void evaluateControls(double t, const double* z, double* cmd) const;

    const DynamicalSystem& system_;
    FlightKinematics kinematics_;
    ControlSchedule schedule_;
    Vector p0_;
    Eigen::Index n_ = 0, nact_ = 0, naux_ = 0;
    bool needs_flight_state_ = false;  ///< a feedback term or an auxiliary reads s_
    std::vector<Channel> channels_;
    mutable Vector p_;
    mutable double left_limit_at_ = std::numeric_limits<double>::quiet_NaN();
    mutable FlightState s_;
    mutable FlightRates d_;
    mutable std::vector<double> cmd_;
};

}  // namespace spinscape::core
