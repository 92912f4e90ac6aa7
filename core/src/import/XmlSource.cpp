#include "XmlSource.h"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "spinscape/core/Error.h"

namespace spinscape::core {

namespace fs = std::filesystem;

const XmlElement* XmlSource::load(const fs::path& file) {
    std::error_code ec;
    if (!fs::is_regular_file(file, ec))
        throw InputError(file.filename().string() + ": cannot read the file (" + file.string() + " does not exist)");
    auto doc = std::make_unique<tinyxml2::XMLDocument>();
    if (doc->LoadFile(file.string().c_str()) != tinyxml2::XML_SUCCESS) {
        // tinyxml2's text reads "Error=XML_ERROR_X ErrorID=n (0xn) Line number=7: detail":
        // keep the error's name, in words, and the detail.
        std::string name = doc->ErrorName() ? doc->ErrorName() : "XML_ERROR";
        if (name.rfind("XML_ERROR_", 0) == 0) name = name.substr(10);
        for (char& c : name) c = c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        const std::string text = doc->ErrorStr() ? doc->ErrorStr() : "";
        const auto colon = text.find(": ");
        const std::string detail = colon == std::string::npos ? "" : " (" + text.substr(colon + 2) + ")";
        throw InputError(file.filename().string() + ":" + std::to_string(doc->ErrorLineNum()) + ": malformed XML: " + name +
                         detail);
    }
    const XmlElement* root = doc->RootElement();
    if (!root) throw InputError(file.filename().string() + ": malformed XML: no root element");
    files_[doc.get()] = file;
    docs_.push_back(std::move(doc));
    return root;
}

const XmlElement* XmlSource::resolveInclude(const XmlElement* e) {
    const char* f = e->Attribute("file");
    if (!f) return e;
    fs::path target = pathOf(e).parent_path() / f;
    std::error_code ec;
    if (!fs::exists(target, ec) && target.extension().empty()) target += ".xml";
    if (!fs::exists(target, ec))
        fail(e, std::string("included file '") + f + "' not found (looked for " + target.string() + ")");
    return load(target);
}

fs::path XmlSource::pathOf(const XmlElement* e) const {
    const auto it = files_.find(e->GetDocument());
    return it == files_.end() ? fs::path("?") : it->second;
}

std::string XmlSource::fileOf(const XmlElement* e) const { return pathOf(e).filename().string(); }

std::string XmlSource::where(const XmlElement* e) const {
    std::vector<std::string> parts;
    for (const tinyxml2::XMLNode* n = e; n && n->ToElement(); n = n->Parent()) {
        const XmlElement* el = n->ToElement();
        std::string part = el->Name();
        int index = 0, count = 0;
        if (const tinyxml2::XMLNode* p = el->Parent()) {
            for (const XmlElement* s = p->FirstChildElement(el->Name()); s; s = s->NextSiblingElement(el->Name())) {
                ++count;
                if (s == el) index = count;
            }
        }
        // The identifying attribute of JSBSim (name) and DAVE-ML (varID, bpID, gtID) elements.
        const char* key = nullptr;
        for (const char* k : {"name", "varID", "bpID", "gtID"})
            if (!key && el->Attribute(k)) key = k;
        // append() rather than operator+ chains: GCC 12 -O3 warns falsely (-Wrestrict) on those.
        if (key) part.append("[@").append(key).append("='").append(el->Attribute(key)).append("']");
        else if (count > 1) part.append("[").append(std::to_string(index)).append("]");
        parts.push_back(part);
    }
    std::string path;
    for (auto it = parts.rbegin(); it != parts.rend(); ++it) path.append("/").append(*it);
    return fileOf(e) + ":" + std::to_string(e->GetLineNum()) + ": " + path;
}

void XmlSource::fail(const XmlElement* e, const std::string& problem) const {
    throw InputError(where(e) + ": " + problem);
}

std::string XmlSource::text(const XmlElement* e) {
    const char* t = e->GetText();
    if (!t) return "";
    std::string s = t;
    const auto b = s.find_first_not_of(" \t\r\n");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::string XmlSource::attribute(const XmlElement* e, const char* name) {
    const char* a = e->Attribute(name);
    return a ? a : "";
}

double XmlSource::number(const XmlElement* e) const {
    const std::string t = text(e);
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(t.c_str(), &end);
    if (t.empty() || *end != '\0' || errno == ERANGE || !std::isfinite(v))
        fail(e, "'" + t + "' is not a finite number");
    return v;
}

std::vector<std::pair<double, int>> XmlSource::numbers(const XmlElement* e) const {
    std::vector<std::pair<double, int>> out;
    const char* t = e->GetText();
    if (!t) return out;
    int line = e->GetLineNum();
    const char* p = t;
    while (*p) {
        if (*p == '\n') { ++line; ++p; continue; }
        if (std::isspace(static_cast<unsigned char>(*p)) || *p == ',') { ++p; continue; }
        char* end = nullptr;
        errno = 0;
        const double v = std::strtod(p, &end);
        if (end == p || errno == ERANGE || !std::isfinite(v)) {
            std::string token;
            for (const char* q = p; *q && !std::isspace(static_cast<unsigned char>(*q)) && *q != ','; ++q) token += *q;
            throw InputError(fileOf(e) + ":" + std::to_string(line) + ": " + where(e).substr(where(e).find(": ") + 2) +
                             ": '" + token + "' is not a finite number");
        }
        out.emplace_back(v, line);
        p = end;
    }
    return out;
}

double XmlSource::childNumber(const XmlElement* parent, const char* name, double fallback, bool required) const {
    const XmlElement* c = parent->FirstChildElement(name);
    if (!c) {
        if (required) fail(parent, std::string("missing required element <") + name + ">");
        return fallback;
    }
    const std::string unit = attribute(c, "unit");
    const double v = number(c);
    if (unit.empty()) return v;
    const double f = xmlUnitToSi(unit);
    if (f == 0.0) fail(c, "unknown unit '" + unit + "'");
    return v * f;
}

double xmlUnitToSi(const std::string& u) {
    constexpr double ft = 0.3048, slug = 14.593902937206364;
    if (u == "M") return 1.0;
    if (u == "FT") return ft;
    if (u == "IN") return ft / 12.0;
    if (u == "M2") return 1.0;
    if (u == "FT2") return ft * ft;
    if (u == "KG") return 1.0;
    if (u == "LBS") return 0.45359237;  // pound-mass: JSBSim weights are masses (slug = lbs / 32.174)
    if (u == "N") return 1.0;
    if (u == "SLUG*FT2") return slug * ft * ft;
    if (u == "KG*M2") return 1.0;
    if (u == "DEG") return 3.14159265358979323846 / 180.0;
    if (u == "RAD") return 1.0;
    return 0.0;
}

}  // namespace spinscape::core
