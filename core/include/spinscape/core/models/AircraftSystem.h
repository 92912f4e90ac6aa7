#pragma once
// What every aircraft formulation shares besides its equations: the data it was built from,
// the aerodynamic state of a given (x, p), the table-edge flags and the moment balance.

#include <memory>

#include "spinscape/core/aircraft/AircraftData.h"
#include "spinscape/core/models/MomentBalance.h"

namespace spinscape::core {

/// Mixin of the aircraft formulations (see AircraftFormulations.h).
class AircraftSystem : public MomentBalanceProvider {
public:
    explicit AircraftSystem(std::shared_ptr<const AircraftData> data) : data_(std::move(data)) {}
    const std::shared_ptr<const AircraftData>& data() const { return data_; }

    /// The motion variables and controls the aerodynamics sees at (x, p).
    virtual void aeroInputs(ConstVectorRef x, ConstVectorRef p, AeroState& s,
                            Controls& u) const = 0;

    MomentBalance momentBalance(ConstVectorRef x, ConstVectorRef p) const override {
        AeroState s;
        Controls u;
        aeroInputs(x, p, s, u);
        return aircraftMomentBalance(*data_, s, u);
    }

    EvaluationFlags aeroFlags(ConstVectorRef x, ConstVectorRef p) const {
        AeroState s;
        Controls u;
        aeroInputs(x, p, s, u);
        return data_->aerodynamics->flags(s, u);
    }

protected:
    std::shared_ptr<const AircraftData> data_;
};

}  // namespace spinscape::core
