#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "vellum/base/result.h"

namespace vellum {

/// The limit a whole-input reader uses unless it has a reason for another: 64 MiB (an SVG
/// document, an image file, a decompressed SVGZ).
inline constexpr std::size_t kDefaultReadLimitBytes = std::size_t{64} << 20;

/// How read_file_bounded() treats a path.
struct ReadOptions {
    /// The most bytes accepted. Reading stops at one byte more, whatever the file's size says
    /// (a device reports 0, a pipe nothing), and that is an error. Default:
    /// kDefaultReadLimitBytes.
    std::size_t limit_bytes = kDefaultReadLimitBytes;
    /// Whether a FIFO or a character device may be read (the document named as /dev/stdin or
    /// a named pipe, which users pipe into); it is read to its end or the limit, blocking as a
    /// pipe does. Directories, sockets and block devices are refused whatever this says.
    /// Default: false (regular files only, as for a referenced image or a font).
    bool allow_streams = false;
};

/// Reads the whole of `path`, or refuses with a message that names the file and the reason:
///   kIo    "PATH: No such file or directory" (any open(2) failure, by strerror),
///          "PATH: is a directory", "PATH: is not a regular file", "PATH: read failed: ..."
///   kLimit "PATH: larger than the 64 MiB limit" (the limit as format_byte_limit() says it).
/// The file is opened with O_NONBLOCK and checked with fstat before a byte is read, so a FIFO
/// with no writer never blocks a refusal. An empty file reads as no bytes.
Result<std::vector<std::uint8_t>> read_file_bounded(const std::string& path,
                                                    const ReadOptions& options = {});

/// Reads the open descriptor `fd` (stdin is 0) to its end, or refuses past `limit_bytes`
/// (kLimit) or on a read error (kIo); `name` is how messages call it ("<stdin>"). A
/// non-blocking descriptor is waited on. `fd` stays open.
Result<std::vector<std::uint8_t>> read_fd_bounded(int fd, std::size_t limit_bytes,
                                                  const std::string& name);

/// A limit as messages say it: "64 MiB" for whole MiB, otherwise "1000 bytes".
std::string format_byte_limit(std::size_t bytes);

}  // namespace vellum
