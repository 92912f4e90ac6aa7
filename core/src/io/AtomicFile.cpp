#include "spinscape/core/io/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <system_error>

#include "spinscape/core/Error.h"
#include "spinscape/core/io/TemporaryRegistry.h"

namespace spinscape::core {

namespace fs = std::filesystem;

namespace {
constexpr std::string_view kTempTag = ".spinscape-tmp.";

fs::path temporaryBeside(const fs::path& path) {
    static std::atomic<unsigned long> counter{0};
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    // Built with append() rather than operator+ chains: GCC 12 -O3 warns falsely (-Wrestrict).
    std::string name = ".";
    name.append(path.filename().string())
        .append(kTempTag)
        .append(std::to_string(::getpid()))
        .append(".")
        .append(std::to_string(counter.fetch_add(1)));
    return folder / name;
}

// The folder a file at path would go in; InputError if it is missing or path is a folder.
fs::path requireFolderFor(const fs::path& path) {
    const fs::path folder = path.has_parent_path() ? path.parent_path() : fs::path(".");
    std::error_code ec;
    if (path.empty() || path.filename().empty())
        throw InputError(std::string(1, '\'').append(path.string()).append("': empty file name"));
    if (!fs::is_directory(folder, ec))
        throw InputError(path.string() + ": folder '" + folder.string() + "' does not exist");
    if (fs::is_directory(path, ec)) throw InputError(path.string() + ": is a folder, not a file");
    return folder;
}

/// An existing non-regular file (device, FIFO, socket) at path, following links.
bool isSpecialFile(const fs::path& path) {
    std::error_code ec;
    const fs::file_status st = fs::status(path, ec);
    return !ec && fs::exists(st) && !fs::is_regular_file(st) && !fs::is_directory(st);
}

/// The regular file path stands for: a symbolic link's (final) target, so the link stays.
fs::path resolveLinks(const fs::path& path) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(path, ec))) return path;
    const fs::path target = fs::weakly_canonical(path, ec);
    if (ec) throw InputError(path.string() + ": cannot follow the symbolic link: " + ec.message());
    return target;
}

/// Opens a device or FIFO for writing without blocking (a FIFO with no reader fails).
int openSpecial(const fs::path& path) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd < 0)
        throw InputError(path.string() + ": cannot write to this " +
                         std::string(errno == ENXIO ? "FIFO (no reader)" : "special file") + ": " +
                         std::strerror(errno));
    ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) & ~O_NONBLOCK);
    return fd;
}

void writeThrough(const fs::path& path, const std::function<void(std::ostream&)>& write) {
    std::ostringstream buffer;  // produced first, so a failing writer sends nothing
    write(buffer);
    const std::string bytes = buffer.str();
    const int fd = openSpecial(path);
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) {
            const int err = errno;
            ::close(fd);
            throw InputError(path.string() + ": write failed: " + std::strerror(err));
        }
        done += static_cast<std::size_t>(n);
    }
    ::close(fd);
}

}  // namespace

bool isTemporaryName(const std::string& filename) {
    return filename.size() > kTempTag.size() + 1 && filename[0] == '.' &&
           filename.find(kTempTag) != std::string::npos;
}

void writeFileAtomically(const fs::path& given, const std::function<void(std::ostream&)>& write) {
    requireFolderFor(given);
    if (isSpecialFile(given)) return writeThrough(given, write);
    const fs::path path = resolveLinks(given);
    const fs::path folder = requireFolderFor(path);
    std::error_code ec;
    const TemporaryFile tmp(temporaryBeside(path));
    try {
        std::ofstream out(tmp.path(), std::ios::binary | std::ios::trunc);
        if (!out) throw InputError(given.string() + ": cannot write in '" + folder.string() + "'");
        write(out);
        out.flush();
        if (!out) throw InputError(given.string() + ": write failed (disk full?)");
        out.close();
        fs::rename(tmp.path(), path, ec);
        if (ec) throw InputError(given.string() + ": cannot replace file: " + ec.message());
    } catch (...) {
        fs::remove(tmp.path(), ec);
        throw;
    }
}

void writeFileAtomically(const fs::path& path, std::string_view bytes) {
    writeFileAtomically(path, [&](std::ostream& out) {
        out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    });
}

void checkWritable(const fs::path& given) {
    requireFolderFor(given);
    if (isSpecialFile(given)) {
        if (::access(given.c_str(), W_OK) != 0)
            throw InputError(given.string() + ": cannot write to this special file");
        return;
    }
    const fs::path path = resolveLinks(given);
    const fs::path folder = requireFolderFor(path);
    std::error_code ec;
    const TemporaryFile tmp(temporaryBeside(path));
    {
        std::ofstream probe(tmp.path());
        if (!probe) throw InputError(given.string() + ": cannot write in '" + folder.string() + "'");
    }
    fs::remove(tmp.path(), ec);
}

}  // namespace spinscape::core
