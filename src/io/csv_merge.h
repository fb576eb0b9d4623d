#pragma once
// Results tables updated by a partial run (mtc bench --filter): the rows it measured
// replace the rows of the same case, every other row stays, so a filtered run never erases
// what it did not measure.
#include <string>

namespace mtc::io {

// `fresh` (header + rows) merged into `existing`, rows keyed by their first column. When the
// headers differ (the table's format changed) the result is `fresh`.
std::string merge_csv_rows(const std::string& existing, const std::string& fresh);

}  // namespace mtc::io
