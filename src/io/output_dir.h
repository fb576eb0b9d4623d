#pragma once
// Output folders: created on demand and checked for writability up front, so a long run
// never fails at its end because of a typo in --out.
#include <string>

#include "io/atomic_file.h"  // write_file_atomic, beside the folders it writes into

namespace mtc::io {

// Creates `dir` (and parents) and checks a file can be written in it.
// Throws std::runtime_error("cannot write to output folder '<dir>': <reason>").
void ensure_writable_dir(const std::string& dir);

}  // namespace mtc::io
