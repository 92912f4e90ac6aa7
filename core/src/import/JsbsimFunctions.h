#pragma once
// JSBSim function trees and tables as FunctionGraph nodes: <product>, <sum>, <difference>,
// <quotient>, <pow>, <abs>, <sign>, <sin>, <cos>, <min>, <max>, <table> (1-3 independent
// variables), <value>, <property>, and named <function>s referenced by property name
// (with cycle detection). Properties map to the aerodynamic state, the controls and
// the metrics (JsbsimProperties). Private to core/src/import.

#include <map>
#include <string>
#include <vector>

#include "XmlSource.h"
#include "spinscape/core/import/FunctionGraph.h"
#include "spinscape/core/import/ImportReport.h"

namespace spinscape::core {

/// The metrics the properties metrics/... and aero/bi2vel, ci2vel read (file units: ft).
struct JsbsimMetrics {
    double S_ft2 = 0.0, b_ft = 0.0, cbar_ft = 0.0;
    double Sh_ft2 = 0.0, lh_ft = 0.0, Sv_ft2 = 0.0, lv_ft = 0.0, iw_deg = 0.0;
};

class JsbsimFunctions {
public:
    /// qbar_input: aero/qbar-psf is the graph's dynamic-pressure input, else the constant 1.
    JsbsimFunctions(XmlSource& xml, FunctionGraph& graph, const JsbsimMetrics& metrics, ImportReport& report,
                    bool qbar_input)
        : xml_(xml), g_(graph), m_(metrics), report_(report), qbar_input_(qbar_input) {}

    /// Makes a named <function name="..."> available to property references.
    void declare(const XmlElement* function);
    /// The node of a <function> element (its one expression child).
    int function(const XmlElement* function);
    /// The node of a property reference ("-" prefix negates) made at element e.
    int property(const std::string& name, const XmlElement* e);

private:
    int expression(const XmlElement* e);
    std::vector<int> operands(const XmlElement* e, size_t min_count, size_t max_count);
    int table(const XmlElement* e);
    int mapped(const std::string& name, const XmlElement* e);

    XmlSource& xml_;
    FunctionGraph& g_;
    JsbsimMetrics m_;
    ImportReport& report_;
    bool qbar_input_;
    std::map<std::string, const XmlElement*> declared_;
    std::map<std::string, int> built_;        // named functions and mapped properties
    std::vector<std::string> building_;       // the chain being built (cycle detection)
};

}  // namespace spinscape::core
