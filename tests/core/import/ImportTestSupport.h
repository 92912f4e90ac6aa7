#pragma once
// Helpers of the import tests: files written into a fresh temp folder, expected errors.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include "spinscape/core/Error.h"
#include "ScratchFolder.h"

namespace spinscape::core::testing {

/// A fresh folder of this test process (emptied first).
inline std::filesystem::path freshDir(const std::string& name) {
    return spinscape::testing::scratchFolder("import_" + name);
}

inline std::filesystem::path writeFile(const std::filesystem::path& path, const std::string& text) {
    std::ofstream(path) << text;
    return path;
}

/// f must throw InputError whose message contains every piece; returns the message.
inline std::string expectError(const std::function<void()>& f, std::initializer_list<std::string> pieces) {
    try {
        f();
    } catch (const InputError& e) {
        const std::string m = e.what();
        for (const auto& p : pieces) EXPECT_NE(m.find(p), std::string::npos) << "'" << p << "' not in: " << m;
        EXPECT_EQ(m.find('\n'), std::string::npos) << "message must be one line: " << m;
        return m;
    } catch (const std::exception& e) {
        ADD_FAILURE() << "not an InputError: " << e.what();
        return "";
    }
    ADD_FAILURE() << "no error";
    return "";
}

/// Replaces the first occurrence of from by to (which must exist).
inline std::string replaced(std::string text, const std::string& from, const std::string& to) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    return text;
}

}  // namespace spinscape::core::testing
