#include "spinscape/core/session/Session.h"

#include <fstream>
#include <set>
#include <sstream>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/JsonInput.h"
#include "spinscape/core/io/AtomicFile.h"
#include "spinscape/core/io/ResourceDir.h"

namespace spinscape::core {

using nlohmann::json;

const SessionRun* Session::findRun(const std::string& id) const {
    for (const auto& r : runs)
        if (r.id == id) return &r;
    return nullptr;
}

std::string lineColumnOf(const std::string& text, std::size_t byte) {
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < text.size() && i + 1 < byte; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return std::to_string(line) + ":" + std::to_string(column);
}

namespace {

std::string requireString(const json& object, const std::string& key, const std::string& where) {
    if (!object.contains(key)) throw InputError(where + ": missing \"" + key + "\"");
    if (!object[key].is_string()) throw InputError(where + "/" + key + ": must be a string");
    const std::string value = object[key].get<std::string>();
    if (value.empty()) throw InputError(where + "/" + key + ": must not be empty");
    return value;
}

template <typename Item>
std::vector<Item> parseItems(const json& root, const std::string& key, const std::string& source,
                             std::set<std::string>& ids) {
    std::vector<Item> items;
    if (!root.contains(key)) return items;
    if (!root[key].is_array()) throw InputError(source + ": /" + key + ": must be an array");
    for (std::size_t i = 0; i < root[key].size(); ++i) {
        const std::string where = source + ": /" + key + "/" + std::to_string(i);
        const json& entry = root[key][i];
        if (!entry.is_object()) throw InputError(where + ": must be an object");
        Item item{requireString(entry, "id", where), requireString(entry, "type", where), entry};
        if (!ids.insert(item.id).second)
            throw InputError(where + "/id: duplicate id \"" + item.id + "\"");
        items.push_back(std::move(item));
    }
    return items;
}

}  // namespace

Session parseSession(const json& root, const std::string& source) {
    if (!root.is_object()) throw InputError(source + ": a session must be a JSON object");
    if (root.value("format", "") != "spinscape-session")
        throw InputError(source + ": /format: expected \"spinscape-session\"");
    if (!root.contains("version") || !root["version"].is_number_integer())
        throw InputError(source + ": /version: missing or not an integer");
    const int version = root["version"].get<int>();
    if (version < 1 || version > Session::kFormatVersion)
        throw InputError(source + ": /version: " + std::to_string(version) +
                         " is not supported (this build reads 1.." +
                         std::to_string(Session::kFormatVersion) + ")");
    Session session;
    session.title = root.value("title", "");
    session.description = root.value("description", "");
    std::set<std::string> run_ids, figure_ids;
    session.runs = parseItems<SessionRun>(root, "runs", source, run_ids);
    session.figures = parseItems<SessionFigure>(root, "figures", source, figure_ids);
    if (root.contains("view")) session.view = root["view"];
    static const std::set<std::string> known = {"format", "version", "title", "description",
                                                "runs",   "figures", "view"};
    for (const auto& [key, value] : root.items())
        if (!known.count(key)) session.warnings.push_back(source + ": /" + key + ": unknown key, ignored");
    // Second phase: every run a figure names must exist.
    for (std::size_t i = 0; i < session.figures.size(); ++i) {
        const json& spec = session.figures[i].spec;
        std::vector<std::string> refs;
        if (spec.contains("run") && spec["run"].is_string()) refs.push_back(spec["run"]);
        if (spec.contains("runs") && spec["runs"].is_array())
            for (const auto& r : spec["runs"])
                if (r.is_string()) refs.push_back(r);
        for (const auto& ref : refs)
            if (!session.findRun(ref))
                throw InputError(source + ": /figures/" + std::to_string(i) + "/run: no run with id \"" +
                                 ref + "\"");
    }
    return session;
}

Session loadSession(const std::filesystem::path& path) {
    // Regular files within the size limit; syntax errors and duplicate keys with positions.
    const json root = readJsonInput(path, "session file");
    return parseSession(root, path.string());
}

namespace {
// Runs and figures are stored as their spec with id and type written back.
template <typename Item>
json itemsJson(const std::vector<Item>& items) {
    json array = json::array();
    for (const auto& item : items) {
        json entry = item.spec;
        entry["id"] = item.id;
        entry["type"] = item.type;
        array.push_back(entry);
    }
    return array;
}
}  // namespace

json toJson(const Session& session) {
    json root = {{"format", "spinscape-session"}, {"version", Session::kFormatVersion}};
    if (!session.title.empty()) root["title"] = session.title;
    if (!session.description.empty()) root["description"] = session.description;
    root["runs"] = itemsJson(session.runs);
    root["figures"] = itemsJson(session.figures);
    root["view"] = session.view;
    return root;
}

void saveSession(const Session& session, const std::filesystem::path& path) {
    writeFileAtomically(path, toJson(session).dump(2) + "\n");
}

std::filesystem::path exampleSessionPath() {
    return resourceDir() / "sessions" / "example.json";
}

}  // namespace spinscape::core
