#pragma once

#include <string>
#include <vector>

namespace vellum::cli {

/// `vellum compare A.png B.png [--diff OUT.png] [--json]` (the words after "compare"): prints
/// the difference statistics of image/diff.h on stdout. Returns the exit status.
int run_compare(const std::vector<std::string>& argv);

}  // namespace vellum::cli
