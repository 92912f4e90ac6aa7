#include "spinscape/core/io/JsonInput.h"

#include <set>
#include <vector>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/InputFile.h"

namespace spinscape::core {

using nlohmann::json;

namespace {

// One open container while parsing: its keys so far (objects) or element count (arrays).
struct Frame {
    bool object = true;
    std::set<std::string> keys;
    std::string key;
    std::size_t index = 0;
};

std::string escapePointer(const std::string& key) {
    std::string out;
    for (char c : key) {
        if (c == '~') out.append("~0");
        else if (c == '/') out.append("~1");
        else out.push_back(c);
    }
    return out;
}

std::string pointerOf(const std::vector<Frame>& stack, std::size_t depth) {
    std::string p;
    // Built with append(): GCC 12 -O3 warns falsely (-Wrestrict) on "literal" + string.
    for (std::size_t k = 0; k < depth; ++k)
        p.append("/").append(stack[k].object ? escapePointer(stack[k].key) : std::to_string(stack[k].index));
    return p;
}

// Moves the parent's position on after a value (or a whole container) ended.
void advance(std::vector<Frame>& stack) {
    if (!stack.empty() && !stack.back().object) ++stack.back().index;
}

[[noreturn]] void syntaxError(std::string_view text, const std::string& source, std::size_t byte,
                              std::string what) {
    // byte is the 1-based offset of the offending byte (size + 1 at the end of input).
    const std::size_t offset = std::min<std::size_t>(byte > 0 ? byte - 1 : 0, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    // Drop nlohmann's "[json.exception.parse_error.101] parse error at line 1, column 2: ".
    if (auto colon = what.find(": "); colon != std::string::npos) what = what.substr(colon + 2);
    std::string m = source;
    m.append(":").append(std::to_string(line)).append(":").append(std::to_string(column));
    throw InputError(m.append(": malformed JSON: ").append(what));
}

}  // namespace

json parseJsonText(std::string_view text, const std::string& source) {
    std::vector<Frame> stack;
    auto check = [&](int /*depth*/, json::parse_event_t event, json& parsed) {
        switch (event) {
            case json::parse_event_t::object_start: stack.push_back(Frame{true, {}, {}, 0}); break;
            case json::parse_event_t::array_start: stack.push_back(Frame{false, {}, {}, 0}); break;
            case json::parse_event_t::key: {
                Frame& f = stack.back();
                f.key = parsed.get<std::string>();
                if (!f.keys.insert(f.key).second) {
                    std::string m = source;
                    m.append(": ").append(pointerOf(stack, stack.size())).append(": duplicate key '");
                    m.append(f.key).append("' (each key once per object)");
                    throw InputError(m);
                }
                break;
            }
            case json::parse_event_t::object_end:
            case json::parse_event_t::array_end:
                stack.pop_back();
                advance(stack);
                break;
            case json::parse_event_t::value: advance(stack); break;
        }
        return true;
    };
    try {
        return json::parse(text.begin(), text.end(), check);
    } catch (const json::parse_error& e) {
        syntaxError(text, source, e.byte, e.what());
    } catch (const json::exception& e) {
        // e.g. out_of_range.406 "number overflow parsing '1e400'": no position is reported.
        std::string what = e.what();
        if (auto bracket = what.find("] "); bracket != std::string::npos) what = what.substr(bracket + 2);
        std::string m = source;
        throw InputError(m.append(": malformed JSON: ").append(what));
    }
}

json readJsonInput(const std::filesystem::path& path, const std::string& what) {
    return parseJsonText(readInputFile(path, what), path.string());
}

}  // namespace spinscape::core
