#pragma once
#include <string>

namespace mtc::io {

// A stable, file-name-safe name for this kind of machine (CPU model + logical cores),
// used for bench/results/<machine>/: hostnames of containers change every boot.
std::string machine_name();

// `git rev-parse --short HEAD` of the working directory, or "unknown" outside a checkout.
std::string git_revision();

// Current UTC time as ISO 8601 (for result metadata; never used by the simulation).
std::string utc_timestamp();

}  // namespace mtc::io
