#pragma once
/// @file
/// The data tables the library ships, compiled into it: a program needs no path to read the model's
/// defaults (the measured ranges of motion, the ANSUR II ratios, the strength curves, the anthropometric
/// tables). The one copy of each is python/manikin/data/<path> in the source tree (its provenance in the
/// folder's README and docs/); `cmake --install` also puts it under share/manikin/<path> (manikin_DATA_DIR).

#include <string_view>
#include <vector>

#include "manikin/core/csv.hpp"

namespace manikin {

/// The text of the shipped file `path` (relative, e.g. "strength/anderson2007.csv"); throws
/// InvalidArgument listing the shipped files when there is none.
std::string_view shipped_data_text(std::string_view path);

/// The shipped files' paths.
std::vector<std::string_view> shipped_data_paths();

/// The shipped CSV file `path` parsed (parse_csv), once per process (thread-safe).
const CsvTable& shipped_table(std::string_view path);

}  // namespace manikin
