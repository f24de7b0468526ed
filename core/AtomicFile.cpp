#include "core/AtomicFile.h"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "core/Errors.h"

namespace unbolt {

namespace {
void writeAll(int fd, const std::string& data, const std::string& where) {
    const char* p = data.data();
    std::size_t left = data.size();
    while (left > 0) {
        const ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            const std::string err = std::strerror(errno);
            ::close(fd);
            throw InputError(where, "cannot write: " + err, "check free disk space and permissions");
        }
        p += n;
        left -= static_cast<std::size_t>(n);
    }
}
}  // namespace

void writeFileAtomic(const std::filesystem::path& path, const std::string& content) {
    const std::string where = path.string();
    if (path.has_parent_path()) {
        std::error_code ec;
        std::filesystem::create_directories(path.parent_path(), ec);
    }
    const std::string tmp = where + ".tmp." + std::to_string(::getpid());
    const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    if (fd < 0)
        throw InputError(where, std::string("cannot create file: ") + std::strerror(errno),
                         "check that the folder exists and is writable");
    writeAll(fd, content, where);
    ::fsync(fd);
    ::close(fd);
    if (::rename(tmp.c_str(), where.c_str()) != 0) {
        const std::string err = std::strerror(errno);
        ::unlink(tmp.c_str());
        throw InputError(where, "cannot move the finished file into place: " + err);
    }
}

void appendLineDurable(const std::filesystem::path& path, const std::string& line) {
    const std::string where = path.string();
    const int fd = ::open(where.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd < 0)
        throw InputError(where, std::string("cannot open for appending: ") + std::strerror(errno),
                         "check that the folder exists and is writable");
    writeAll(fd, line + "\n", where);
    ::fsync(fd);
    ::close(fd);
}

}  // namespace unbolt
