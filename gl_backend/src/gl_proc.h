#pragma once

// The loader type shared by the context code (which includes the platform GL headers) and the
// function table (which includes glcorearb.h); the two header sets clash, so this one has
// neither.

namespace vellum::gl {

/// A GL function pointer as the context loaders return it.
using ProcAddress = void (*)();
/// Looks up one entry point by name; returns null when the driver lacks it.
using GetProcFn = ProcAddress (*)(const char* name);

}  // namespace vellum::gl
