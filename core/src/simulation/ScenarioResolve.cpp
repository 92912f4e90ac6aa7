// Phase two of reading a scenario: names and display units resolved against a system.
#include <cmath>

#include "spinscape/core/Error.h"
#include "spinscape/core/simulation/JsonCursor.h"
#include "spinscape/core/simulation/ScenarioFile.h"

namespace spinscape::core {
namespace {

std::vector<std::pair<double, double>> points(const JsonCursor& c, double xs, double ys) {
    std::vector<std::pair<double, double>> out;
    for (size_t i = 0; i < c.size(); ++i) {
        JsonCursor p = c.at(i);
        if (p.size() != 2) p.fail("expected [x, y]");
        out.emplace_back(p.at(0).number() / xs, p.at(1).number() / ys);
        if (i > 0 && !(out[i].first > out[i - 1].first))
            p.fail("x values must increase strictly");
    }
    if (out.empty()) c.fail("needs at least one point");
    return out;
}

/// One input term; `scale` = display_per_internal of the driven quantity.
SignalTerm parseTerm(const JsonCursor& in, double scale) {
    SignalTerm t;
    const std::string type = in.child("type").string();
    if (type == "step") {
        in.allowOnly({"type", "time", "amplitude"});
        t.kind = SignalTerm::Kind::Step;
        t.start = in.child("time").number();
        t.amplitude = in.child("amplitude").number() / scale;
    } else if (type == "ramp") {
        in.allowOnly({"type", "start", "end", "rate", "change"});
        t.kind = SignalTerm::Kind::Ramp;
        t.start = in.number("start", 0.0);
        t.end = in.number("end", 1e300);
        if (in.has("rate") == in.has("change")) in.fail("give exactly one of rate or change");
        if (in.has("change")) {
            if (!in.has("end")) in.fail("change needs an end time");
            t.rate = in.child("change").number() / scale / (t.end - t.start);
        } else {
            t.rate = in.child("rate").number() / scale;
        }
        if (!(t.end > t.start)) in.fail("end must be after start");
    } else if (type == "doublet") {
        in.allowOnly({"type", "start", "width", "amplitude"});
        t.kind = SignalTerm::Kind::Doublet;
        t.start = in.number("start", 0.0);
        t.width = in.child("width").number();
        if (!(t.width > 0.0)) in.child("width").fail("must be > 0 s");
        t.amplitude = in.child("amplitude").number() / scale;
    } else if (type == "sine") {
        in.allowOnly({"type", "start", "end", "period", "amplitude", "phase"});
        t.kind = SignalTerm::Kind::Sine;
        t.start = in.number("start", 0.0);
        t.end = in.number("end", 1e300);
        t.period = in.child("period").number();
        if (!(t.period > 0.0)) in.child("period").fail("must be > 0 s");
        t.amplitude = in.child("amplitude").number() / scale;
        t.phase = in.number("phase", 0.0) / kDegPerRad;
    } else {
        in.allowOnly({"type", "points"});
        t.kind = SignalTerm::Kind::Table;
        t.table = points(in.child("points"), 1.0, scale);
    }
    return t;
}

Signal parseSignal(const JsonCursor& list, double scale) {
    Signal s;
    for (size_t i = 0; i < list.size(); ++i) s.terms.push_back(parseTerm(list.at(i), scale));
    return s;
}

FeedbackTerm parseFeedback(const JsonCursor& c, const DynamicalSystem& sys, double out_scale) {
    c.allowOnly({"of", "gain", "reference", "schedule"});
    FeedbackTerm f;
    f.of = c.child("of").string();
    const double in_scale = displayScale(sys, f.of);
    // gain is display(channel) per display(of): K1 [deg aileron per deg/s of roll rate].
    f.gain = c.child("gain").number() * in_scale / out_scale;
    if (c.has("reference")) f.reference = parseSignal(c.child("reference"), in_scale);
    if (c.has("schedule")) {
        JsonCursor s = c.child("schedule");
        s.allowOnly({"of", "points"});
        f.scheduled_by = s.child("of").string();
        f.schedule = points(s.child("points"), displayScale(sys, f.scheduled_by), 1.0);
    }
    return f;
}

}  // namespace

ControlSchedule buildSchedule(const ScenarioFile& scenario, const DynamicalSystem& system) {
    ControlSchedule schedule;
    JsonCursor root(scenario.document, scenario.file);
    if (!root.has("controls")) return schedule;
    JsonCursor controls = root.child("controls");
    for (const auto& name : controls.keys()) {
        JsonCursor c = controls.child(name);
        if (!system.parameterIndex(name))
            c.fail("unknown parameter '" + name + "' of " + system.name());
        const double scale = displayScale(system, name);
        ControlChannel ch;
        ch.parameter = name;
        if (c.has("base")) {
            JsonCursor b = c.child("base");
            if (b.value().is_string()) {
                if (b.string() != "initial") b.fail("expected a number or \"initial\"");
            } else {
                ch.base_is_initial = false;
                ch.base = b.number() / scale;
            }
        }
        if (c.has("inputs")) ch.command = parseSignal(c.child("inputs"), scale);
        if (c.has("feedback"))
            for (size_t i = 0; i < c.child("feedback").size(); ++i)
                ch.feedback.push_back(parseFeedback(c.child("feedback").at(i), system, scale));
        if (c.has("limits")) {
            JsonCursor l = c.child("limits");
            l.allowOnly({"min", "max", "rate", "time_constant"});
            ch.min = l.number("min", ch.min * scale) / scale;
            ch.max = l.number("max", ch.max * scale) / scale;
            if (ch.min > ch.max) l.fail("min > max");
            if (l.has("rate")) {
                ch.rate_limit = l.child("rate").number() / scale;
                if (!(ch.rate_limit > 0.0)) l.child("rate").fail("must be > 0");
            }
            ch.time_constant = l.number("time_constant", 0.0);
            if (ch.time_constant < 0.0) l.child("time_constant").fail("must be >= 0 s");
        }
        schedule.channels.push_back(std::move(ch));
    }
    return schedule;
}

void applyEvents(const ScenarioFile& scenario, const DynamicalSystem& system,
                 EventOptions& options) {
    JsonCursor root(scenario.document, scenario.file);
    if (!root.has("events")) return;
    JsonCursor e = root.child("events");
    e.allowOnly({"departure", "heading_change", "thresholds", "ground", "outside_table"});
    if (e.has("departure")) {
        JsonCursor d = e.child("departure");
        auto& b = options.beta_derivatives;
        if (d.value().is_boolean()) {
            b.enabled = d.boolean();
        } else {
            d.allowOnly({"start_time", "interval", "persistence", "use_beta", "min_betadot", "stop"});
            b.enabled = true;
            b.start_time = d.number("start_time", b.start_time);
            b.interval = d.number("interval", b.interval);
            b.persistence = static_cast<int>(d.number("persistence", b.persistence));
            b.use_beta = d.boolean("use_beta", b.use_beta);
            b.min_betadot = d.number("min_betadot", 0.0) / kDegPerRad;
            b.stop = d.boolean("stop", b.stop);
            if (!(b.interval > 0.0) || b.persistence < 1)
                d.fail("interval must be > 0 s and persistence >= 1");
        }
    }
    if (e.has("heading_change")) {
        JsonCursor h = e.child("heading_change");
        if (h.value().is_boolean()) {
            if (!h.boolean()) options.heading_change = 0.0;
        } else {
            h.allowOnly({"limit", "stop"});
            options.heading_change = h.number("limit", 20.0) / kDegPerRad;
            options.stop_on_heading_change = h.boolean("stop", false);
        }
    }
    auto flagSection = [&](const char* key, bool& enabled, bool& stop) {
        if (!e.has(key)) return;
        JsonCursor g = e.child(key);
        if (g.value().is_boolean()) {
            enabled = g.boolean();
            return;
        }
        g.allowOnly({"stop"});
        enabled = true;
        stop = g.boolean("stop", stop);
    };
    flagSection("ground", options.ground_contact, options.stop_on_ground);
    flagSection("outside_table", options.outside_table, options.stop_on_outside_table);
    if (e.has("thresholds")) {
        JsonCursor list = e.child("thresholds");
        for (size_t i = 0; i < list.size(); ++i) {
            JsonCursor t = list.at(i);
            t.allowOnly({"name", "of", "abs", "above", "below", "stop", "departure"});
            ThresholdEvent th;
            th.column = t.child("of").string();
            th.name = t.string("name", th.column + "_limit");
            th.abs = t.boolean("abs", false);
            if (t.has("above") == t.has("below")) t.fail("give exactly one of above or below");
            th.above = t.has("above");
            th.limit = t.child(th.above ? "above" : "below").number() /
                       displayScale(system, th.column);
            th.stop = t.boolean("stop", false);
            th.type = t.boolean("departure", false) ? "departure" : "threshold";
            options.thresholds.push_back(th);
        }
    }
}

std::optional<SpinReference> buildSpinReference(const ScenarioFile& scenario,
                                                const DynamicalSystem& system) {
    JsonCursor root(scenario.document, scenario.file);
    if (!root.has("spin_state")) return std::nullopt;
    JsonCursor s = root.child("spin_state");
    s.allowOnly({"values", "scales", "description"});
    SpinReference ref;
    JsonCursor values = s.child("values");
    for (const auto& name : values.keys()) {
        const double scale = displayScale(system, name);
        SpinReference::Entry e{name, values.child(name).number() / scale, 1.0 / scale};
        if (s.has("scales") && s.child("scales").has(name)) {
            e.scale = s.child("scales").child(name).number() / scale;
            if (!(e.scale > 0.0)) s.child("scales").child(name).fail("must be > 0");
        }
        ref.entries.push_back(e);
    }
    return ref;
}

}  // namespace spinscape::core
