#pragma once
#include <string>

namespace mtc::io {

// A stable, file-name-safe name for this kind of machine (CPU model + logical cores),
// used for bench/results/<machine>/: hostnames of containers change every boot.
std::string machine_name();

// The git revision of the sources this binary was built from (short hash, "-dirty" when
// src/apps/configs differed from it; "unknown" when built outside a checkout). Recorded at
// build time, so it does not depend on the working directory a run starts in.
std::string git_revision();

// Current UTC time as ISO 8601 (for result metadata; never used by the simulation).
std::string utc_timestamp();

}  // namespace mtc::io
