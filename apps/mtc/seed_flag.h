#pragma once
// Seeds on the command line: a decimal integer from 0 to 2^63 - 1. CLI11 alone would let
// "-3" wrap to 2^64 - 3 in an unsigned seed; this refuses it in one line instead.
#include <CLI/CLI.hpp>

namespace mtc::app {

const CLI::Validator& seed_range();

}  // namespace mtc::app
