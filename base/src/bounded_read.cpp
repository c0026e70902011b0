// One bounded reader for every whole-input read (bounded_read.h): the document, image files,
// font files and the PNGs `vellum compare` reads. It reads in chunks and stops one byte past
// the limit, because neither a file's reported size (0 for /dev/zero) nor a pipe's (none)
// can be trusted.

#include "vellum/base/bounded_read.h"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>

namespace vellum {
namespace {

// Bytes asked of each read(2): large enough that syscalls do not dominate, small enough that
// the last chunk overshoots the limit by little.
constexpr std::size_t kChunkBytes = std::size_t{64} << 10;

Error errno_error(const std::string& name, const std::string& what, int err) {
    return make_error(ErrorCode::kIo, name + ": " + what + std::strerror(err));
}

// Closes a descriptor this file opened.
class FdCloser {
  public:
    explicit FdCloser(int fd) : fd_(fd) {}
    FdCloser(const FdCloser&) = delete;
    FdCloser& operator=(const FdCloser&) = delete;
    ~FdCloser() {
        if (fd_ >= 0) ::close(fd_);
    }
    int get() const { return fd_; }

  private:
    int fd_;
};

// Why a file of this type is not read, or nullopt when it may be.
std::optional<std::string> refusal(const struct stat& st, bool allow_streams) {
    if (S_ISREG(st.st_mode)) return std::nullopt;
    if (S_ISDIR(st.st_mode)) return "is a directory";
    if (allow_streams && (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode))) return std::nullopt;
    return "is not a regular file";
}

}  // namespace

std::string format_byte_limit(std::size_t bytes) {
    constexpr std::size_t kMiB = std::size_t{1} << 20;
    if (bytes >= kMiB && bytes % kMiB == 0) return std::to_string(bytes / kMiB) + " MiB";
    return std::to_string(bytes) + " bytes";
}

Result<std::vector<std::uint8_t>> read_fd_bounded(int fd, std::size_t limit_bytes,
                                                  const std::string& name) {
    std::vector<std::uint8_t> bytes;
    // A regular file's size sizes the buffer once (a hint only: the file may change while it is
    // read, and the loop below is what bounds it).
    struct stat st {};
    if (::fstat(fd, &st) == 0 && S_ISREG(st.st_mode) && st.st_size > 0) {
        bytes.reserve(std::min(static_cast<std::size_t>(st.st_size), limit_bytes) + 1);
    }
    const std::size_t cap = limit_bytes == SIZE_MAX ? limit_bytes : limit_bytes + 1;
    while (bytes.size() < cap) {
        const std::size_t old = bytes.size();
        const std::size_t want = old + std::min(kChunkBytes, cap - old);
        if (want > bytes.capacity()) {
            // Doubling, but straight to the cap once past half of it: an endless stream then
            // peaks at 1.5 times the limit while the buffer moves, not twice (one last move for
            // the byte past the limit) or 3 times (a doubling past the cap).
            std::size_t grown = std::max(want, bytes.capacity() * 2);
            if (grown > cap / 2) grown = cap;
            bytes.reserve(grown);
        }
        bytes.resize(want);
        const ssize_t n = ::read(fd, bytes.data() + old, bytes.size() - old);
        if (n < 0) {
            const int err = errno;
            bytes.resize(old);
            if (err == EINTR) continue;
            if (err == EAGAIN || err == EWOULDBLOCK) {
                // Someone left the descriptor non-blocking (a shared stdin): wait for data.
                pollfd p{fd, POLLIN, 0};
                if (::poll(&p, 1, -1) >= 0 || errno == EINTR) continue;
            }
            return errno_error(name, "read failed: ", err);
        }
        bytes.resize(old + static_cast<std::size_t>(n));
        if (n == 0) break;
    }
    if (bytes.size() > limit_bytes) {
        return make_error(ErrorCode::kLimit,
                          name + ": larger than the " + format_byte_limit(limit_bytes) + " limit");
    }
    return bytes;
}

Result<std::vector<std::uint8_t>> read_file_bounded(const std::string& path,
                                                    const ReadOptions& options) {
    // A FIFO the caller accepts is opened as a pipe is read, waiting for its writer (opened
    // without blocking it would read as empty until one came). Anything else is opened with
    // O_NONBLOCK, so a FIFO that is refused (or that replaced the file since the stat) cannot
    // block the refusal below; O_NOCTTY: a terminal named as input never becomes ours.
    struct stat pre {};
    const bool wait_for_writer =
        options.allow_streams && ::stat(path.c_str(), &pre) == 0 && S_ISFIFO(pre.st_mode);
    FdCloser fd(
        ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NOCTTY | (wait_for_writer ? 0 : O_NONBLOCK)));
    if (fd.get() < 0) return errno_error(path, "", errno);
    struct stat st {};
    if (::fstat(fd.get(), &st) != 0) return errno_error(path, "", errno);
    if (std::optional<std::string> why = refusal(st, options.allow_streams)) {
        return make_error(ErrorCode::kIo, path + ": " + *why);
    }
    if (!S_ISREG(st.st_mode)) {
        // A device (a terminal, /dev/zero) reads blocking, as any program reads it.
        const int flags = ::fcntl(fd.get(), F_GETFL);
        if (flags >= 0) (void)::fcntl(fd.get(), F_SETFL, flags & ~O_NONBLOCK);
    }
    return read_fd_bounded(fd.get(), options.limit_bytes, path);
}

}  // namespace vellum
