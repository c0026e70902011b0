#pragma once

#include <string>

#include "vellum/base/result.h"

namespace vellum {

/// How an output path is written (write_png, PngStreamWriter and so every renderer's file
/// output):
///   - "-" writes stdout;
///   - a symlink is followed to its final target (even one still to be made), and the target is
///     written as below: the link itself stays;
///   - a regular file, or a name not yet taken, is written to a temporary sibling in the
///     target's folder and renamed over it on success, so a failed write never leaves a
///     partial file or touches the old one (an existing file keeps its permission bits);
///   - a character device or a FIFO (/dev/null, a named pipe) is written through, opened for
///     writing itself, never replaced; a FIFO waits for its reader as a pipe does. A failure
///     part-way may leave bytes there, as on stdout;
///   - a directory, a socket or a block device is refused.
/// Checks `path` as the writers would open it, without writing anything, so a caller can
/// refuse a bad output before it renders. Errors (kIo) name the path and the reason:
/// "out/x.png: cannot create a file in 'out': No such file or directory",
/// "x: is a directory", "/dev/sda: is a block device (not written)".
Status check_output_path(const std::string& path);

}  // namespace vellum
