#include "spinscape/core/io/AtomicFile.h"

#include <fstream>
#include <random>
#include <system_error>

#include "spinscape/core/Error.h"

namespace spinscape::core {

namespace fs = std::filesystem;

namespace {
fs::path temporaryBeside(const fs::path& path) {
    static thread_local std::mt19937_64 rng{std::random_device{}()};
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    // Built with append() rather than operator+ chains: GCC 12 -O3 warns falsely (-Wrestrict).
    std::string name = ".";
    name.append(path.filename().string()).append(".tmp-").append(std::to_string(rng() % 1000000007));
    return folder / name;
}
// The folder a file at path would go in; InputError if it is missing or path is a folder.
fs::path requireFolderFor(const fs::path& path) {
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw InputError(path.string() + ": folder '" + folder.string() + "' does not exist");
    if (fs::is_directory(path, ec)) throw InputError(path.string() + ": is a folder, not a file");
    return folder;
}

}  // namespace

void writeFileAtomically(const fs::path& path, const std::function<void(std::ostream&)>& write) {
    const fs::path folder = requireFolderFor(path);
    std::error_code ec;
    const fs::path tmp = temporaryBeside(path);
    try {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(path.string() + ": cannot write in '" + folder.string() + "'");
        write(out);
        out.flush();
        if (!out) throw InputError(path.string() + ": write failed (disk full?)");
        out.close();
        fs::rename(tmp, path, ec);
        if (ec) throw InputError(path.string() + ": cannot replace file: " + ec.message());
    } catch (...) {
        fs::remove(tmp, ec);
        throw;
    }
}

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
    writeFileAtomically(path, [&](std::ostream& out) {
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    });
}

void checkWritable(const fs::path& path) {
    const fs::path folder = requireFolderFor(path);
    std::error_code ec;
    const fs::path tmp = temporaryBeside(path);
    {
        std::ofstream probe(tmp);
        if (!probe) throw InputError(path.string() + ": cannot write in '" + folder.string() + "'");
    }
    fs::remove(tmp, ec);
}

}  // namespace spinscape::core
