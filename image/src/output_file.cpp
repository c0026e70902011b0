// Output files (output_path.h): the one place that decides how an output path is written.
// Replacing through a temporary sibling keeps a failed write from leaving a partial file, but
// only a regular file may be replaced: renaming over /dev/null or a named pipe would put a
// regular file in its place (as root, the system's /dev/null), and renaming over a symlink
// would replace the link instead of writing where it points.

#include "output_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <utility>
#include <vector>

#include "vellum/image/output_path.h"

namespace vellum::detail {
namespace {

// Symlinks followed before giving up, as the kernel's own limit (MAXSYMLINKS, 40 on Linux).
constexpr int kMaxSymlinkHops = 40;

Error io_error(const std::string& path, const std::string& what) {
    return make_error(ErrorCode::kIo, path + ": " + what);
}

std::string folder_of(const std::string& path) {
    const std::string folder = std::filesystem::path(path).parent_path().string();
    return folder.empty() ? "." : folder;
}

// The target of the symlink at `link`, resolved against the link's folder when relative.
std::optional<std::string> read_link(const std::string& link) {
    std::vector<char> buf(256);
    for (;;) {
        const ssize_t n = ::readlink(link.c_str(), buf.data(), buf.size());
        if (n < 0) return std::nullopt;
        if (static_cast<std::size_t>(n) < buf.size()) {
            const std::string target(buf.data(), static_cast<std::size_t>(n));
            if (!target.empty() && target[0] == '/') return target;
            return (std::filesystem::path(link).parent_path() / target).string();
        }
        buf.resize(buf.size() * 2);
    }
}

// The folder a new file is made in must exist and be writable.
Status check_folder(const std::string& path, const std::string& file) {
    const std::string folder = folder_of(file);
    if (::access(folder.c_str(), W_OK | X_OK) != 0) {
        return io_error(path, "cannot create a file in '" + folder + "': " + std::strerror(errno));
    }
    return Ok{};
}

}  // namespace

Result<OutputTarget> resolve_output(const std::string& path) {
    OutputTarget target;
    if (path == "-") {
        target.kind = OutputTarget::Kind::kStdout;
        return target;
    }
    if (path.empty()) return io_error("''", "empty output path");
    struct stat st {};
    if (::stat(path.c_str(), &st) == 0) {
        if (S_ISCHR(st.st_mode) || S_ISFIFO(st.st_mode)) {
            // Opened by the name given: the kernel follows the links, /proc's magic ones
            // (/dev/stdout → /proc/self/fd/1 → a pipe) included.
            target.kind = OutputTarget::Kind::kWriteThrough;
            target.path = path;
            if (::access(path.c_str(), W_OK) != 0) return io_error(path, std::strerror(errno));
            return target;
        }
        if (S_ISDIR(st.st_mode)) return io_error(path, "is a directory");
        if (S_ISBLK(st.st_mode)) return io_error(path, "is a block device (not written)");
        if (!S_ISREG(st.st_mode))
            return io_error(path, "is not a regular file, a device or a FIFO");
        // A regular file, maybe behind links: replaced where it really is, so the links stay.
        std::unique_ptr<char, decltype(&std::free)> real(::realpath(path.c_str(), nullptr),
                                                         &std::free);
        if (!real) return io_error(path, std::strerror(errno));
        target.kind = OutputTarget::Kind::kReplace;
        target.path = real.get();
        target.mode = st.st_mode & 07777;
        if (Status s = check_folder(path, target.path); !s) return s.error();
        return target;
    }
    if (errno != ENOENT) return io_error(path, std::strerror(errno));  // ELOOP, ENOTDIR, ...
    // Nothing there yet: a new name, or a dangling link whose target is made where it points.
    std::string at = path;
    for (int hops = 0;; ++hops) {
        if (::lstat(at.c_str(), &st) != 0) {
            if (errno != ENOENT) return io_error(path, std::strerror(errno));
            break;
        }
        if (!S_ISLNK(st.st_mode)) return io_error(path, "changed while it was checked");
        if (hops >= kMaxSymlinkHops) return io_error(path, std::strerror(ELOOP));
        std::optional<std::string> next = read_link(at);
        if (!next) return io_error(path, std::strerror(errno));
        at = std::move(*next);
    }
    target.kind = OutputTarget::Kind::kReplace;
    target.path = at;
    if (Status s = check_folder(path, at); !s) return s.error();
    return target;
}

Status OutputFile::open(const std::string& path) {
    abandon();
    path_ = path;
    Result<OutputTarget> target = resolve_output(path);
    if (!target) return target.error();
    target_ = std::move(*target);
    switch (target_.kind) {
        case OutputTarget::Kind::kStdout:
            file_ = stdout;
            return Ok{};
        case OutputTarget::Kind::kWriteThrough: {
            // No O_TRUNC or O_CREAT: a device or pipe is written as it is. Opening a FIFO
            // blocks until it has a reader, as the shell's `>` does.
            const int fd = ::open(target_.path.c_str(), O_WRONLY | O_CLOEXEC | O_NOCTTY);
            if (fd < 0) return make_error(ErrorCode::kIo, path + ": " + std::strerror(errno));
            file_ = ::fdopen(fd, "wb");
            if (file_ == nullptr) {
                const int err = errno;
                ::close(fd);
                return make_error(ErrorCode::kIo, path + ": " + std::strerror(err));
            }
            return Ok{};
        }
        case OutputTarget::Kind::kReplace:
            break;
    }
    // O_EXCL on a name unique to this process and call, beside the target so the rename stays
    // in one file system; 0666 so the umask applies as for any file the user creates (mkstemp
    // would force 0600), and a replaced file's own bits are kept.
    static std::atomic<unsigned> counter{0};
    int err = 0;
    for (int attempt = 0; attempt < 100; ++attempt) {
        temp_ = target_.path + ".tmp" + std::to_string(::getpid()) + "-" +
                std::to_string(counter.fetch_add(1));
        const int fd = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd >= 0) {
            if (target_.mode) (void)::fchmod(fd, *target_.mode);
            file_ = ::fdopen(fd, "wb");
            if (file_ != nullptr) return Ok{};
            err = errno;
            ::close(fd);
            break;
        }
        err = errno;
        if (err != EEXIST) {
            temp_.clear();  // Never created: nothing to remove.
            break;
        }
    }
    abandon();
    return make_error(ErrorCode::kIo, path + ": cannot create a file in '" +
                                          folder_of(target_.path) + "': " + std::strerror(err));
}

Status OutputFile::commit() {
    if (file_ == stdout) {
        file_ = nullptr;
        if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0) {
            return make_error(ErrorCode::kIo, "stdout: write failed");
        }
        return Ok{};
    }
    if (file_ == nullptr) return make_error(ErrorCode::kInvalid, path_ + ": not open");
    std::FILE* f = std::exchange(file_, nullptr);
    errno = 0;
    const bool write_ok = std::fflush(f) == 0 && std::ferror(f) == 0;
    const int write_errno = errno;
    const bool close_ok = std::fclose(f) == 0;
    if (!write_ok || !close_ok) {
        const std::string reason = std::strerror(write_ok ? errno : write_errno);
        abandon();
        return make_error(ErrorCode::kIo, path_ + ": write failed: " + reason);
    }
    if (temp_.empty()) return Ok{};  // Written through.
    if (std::rename(temp_.c_str(), target_.path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        abandon();
        return make_error(ErrorCode::kIo, path_ + ": cannot rename into place: " + reason);
    }
    temp_.clear();
    return Ok{};
}

void OutputFile::abandon() {
    if (file_ != nullptr && file_ != stdout) std::fclose(file_);
    file_ = nullptr;
    if (!temp_.empty()) ::unlink(temp_.c_str());
    temp_.clear();
}

}  // namespace vellum::detail

namespace vellum {

Status check_output_path(const std::string& path) {
    Result<detail::OutputTarget> target = detail::resolve_output(path);
    if (!target) return target.error();
    return Ok{};
}

}  // namespace vellum
