#pragma once

#include <sys/types.h>

#include <cstdio>
#include <optional>
#include <string>

#include "vellum/base/result.h"

namespace vellum::detail {

/// Where and how an output path is written (output_path.h has the policy).
struct OutputTarget {
    enum class Kind {
        kStdout,        ///< "-".
        kReplace,       ///< A regular file or a new name: temporary sibling, then rename.
        kWriteThrough,  ///< A character device or a FIFO, opened for writing itself.
    };
    Kind kind = Kind::kReplace;
    /// The name opened: a replaced file's real path (its links resolved, so they stay links),
    /// or the path as given for a device or FIFO (the kernel follows its links).
    std::string path;
    /// The permission bits of the regular file being replaced; nullopt for a new one.
    std::optional<mode_t> mode;
};

/// Resolves `path` as output_path.h says; errors name `path` and the reason.
Result<OutputTarget> resolve_output(const std::string& path);

/// A file opened for writing as output_path.h says: committed (renamed into place) or
/// abandoned (the temporary removed) exactly once; the destructor abandons.
class OutputFile {
  public:
    OutputFile() = default;
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;
    ~OutputFile() { abandon(); }

    /// Opens `path` ("-" is stdout).
    Status open(const std::string& path);
    /// The stream to write; valid between a successful open() and commit()/abandon().
    std::FILE* file() const { return file_; }
    /// Flushes and closes, and moves a temporary file into place.
    Status commit();
    /// Closes and removes the temporary file (bytes already sent to stdout, a device or a FIFO
    /// stay sent).
    void abandon();

  private:
    std::string path_;  // As given, for messages.
    OutputTarget target_;
    std::string temp_;  // The temporary sibling while one exists.
    std::FILE* file_ = nullptr;
};

}  // namespace vellum::detail
