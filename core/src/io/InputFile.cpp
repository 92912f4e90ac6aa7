#include "spinscape/core/io/InputFile.h"

#include <atomic>
#include <fstream>
#include <system_error>

#include "spinscape/core/Error.h"

namespace spinscape::core {

namespace fs = std::filesystem;

namespace {
std::atomic<bool> g_allow_outside{false};

std::string kindOf(fs::file_type type) {
    switch (type) {
        case fs::file_type::directory: return "a folder";
        case fs::file_type::character: return "a character device";
        case fs::file_type::block: return "a block device";
        case fs::file_type::fifo: return "a FIFO (named pipe)";
        case fs::file_type::socket: return "a socket";
        default: return "not a regular file";
    }
}
}  // namespace

void checkInputFile(const fs::path& path, const std::string& what) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);  // follows symbolic links
    if (ec || !fs::exists(st))
        throw InputError(path.string() + ": cannot open " + what + " (missing or unreadable)");
    if (!fs::is_regular_file(st))
        throw InputError(path.string() + ": " + what + " must be a regular file, this is " +
                         kindOf(st.type()));
    const std::uintmax_t size = fs::file_size(path, ec);
    if (!ec && size > kMaxInputFileBytes)
        throw InputError(path.string() + ": " + what + " of " + std::to_string(size >> 20) +
                         " MiB is larger than the limit of " +
                         std::to_string(kMaxInputFileBytes >> 20) + " MiB");
}

std::string readInputFile(const fs::path& path, const std::string& what) {
    checkInputFile(path, what);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw InputError(path.string() + ": cannot open " + what + " (missing or unreadable)");
    std::string text;
    char buffer[1 << 16];
    while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
        text.append(buffer, static_cast<std::size_t>(in.gcount()));
        if (text.size() > kMaxInputFileBytes)
            throw InputError(path.string() + ": " + what + " is larger than the limit of " +
                             std::to_string(kMaxInputFileBytes >> 20) + " MiB");
    }
    if (in.bad()) throw InputError(path.string() + ": read error in " + what);
    return text;
}

void allowPathsOutsideModelFolder(bool allow) { g_allow_outside = allow; }

fs::path modelRelativePath(const fs::path& folder, const std::string& relative,
                           const std::string& where) {
    const fs::path rel(relative);
    const fs::path joined = (folder / rel).lexically_normal();
    if (g_allow_outside) return joined;
    bool leaves = rel.is_absolute() || relative.empty();
    if (!leaves) {
        // Compare canonical forms, so a symbolic link inside the folder that points out of
        // it is caught too.
        std::error_code ec;
        const fs::path base = fs::weakly_canonical(folder.empty() ? fs::path(".") : folder, ec);
        const fs::path target = fs::weakly_canonical(joined.empty() ? fs::path(".") : joined, ec);
        const fs::path inside = target.lexically_relative(base);
        leaves = ec || inside.empty() || *inside.begin() == "..";
    }
    if (leaves)
        throw InputError(where + ": '" + relative +
                         "' is outside the model file's folder (give a path inside it, or "
                         "allow it with --allow-outside-paths)");
    return joined;
}

}  // namespace spinscape::core
