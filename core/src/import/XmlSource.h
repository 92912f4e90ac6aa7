#pragma once
// XML files of an import (tinyxml2, which keeps line numbers): loading with clear errors,
// `file=` includes resolved relative to the including file, and messages that name the
// file, the line and the element path ("f16.xml:42: /fdm_config/aerodynamics/axis[2]:
// ..."). Private to core/src/import (tinyxml2 stays out of the public headers).

#include <tinyxml2.h>

#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace spinscape::core {

using XmlElement = tinyxml2::XMLElement;

class XmlSource {
public:
    /// The root element of file. Throws InputError "<file>: cannot read ..." or
    /// "<file>:<line>: malformed XML: ...".
    const XmlElement* load(const std::filesystem::path& file);
    /// e itself, or, if e has a file= attribute, the root of that file (relative to e's
    /// file; ".xml" appended when the name has no extension and the plain name is absent).
    const XmlElement* resolveInclude(const XmlElement* e);

    /// "<file>:<line>: <element path>".
    std::string where(const XmlElement* e) const;
    [[noreturn]] void fail(const XmlElement* e, const std::string& problem) const;
    /// The file an element comes from (its name only, for messages).
    std::string fileOf(const XmlElement* e) const;
    std::filesystem::path pathOf(const XmlElement* e) const;

    /// The element's text, trimmed ("" if none).
    static std::string text(const XmlElement* e);
    /// The text as one finite number, else fail naming the element.
    double number(const XmlElement* e) const;
    /// Whitespace- or comma-separated finite numbers of the text, each with its line.
    std::vector<std::pair<double, int>> numbers(const XmlElement* e) const;
    /// The child's number (optional child: fallback when absent).
    double childNumber(const XmlElement* parent, const char* name, double fallback, bool required) const;
    static std::string attribute(const XmlElement* e, const char* name);

private:
    std::vector<std::unique_ptr<tinyxml2::XMLDocument>> docs_;
    std::map<const tinyxml2::XMLDocument*, std::filesystem::path> files_;
};

/// Unit factor of a JSBSim length, area, mass (LBS = pound-mass), inertia or angle unit to
/// SI (m, m^2, kg, N, kg m^2, rad), or 0 if unknown.
double xmlUnitToSi(const std::string& unit);

}  // namespace spinscape::core
