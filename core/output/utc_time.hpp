// Wall-clock time stamps for result files (root attributes started_utc, finished_utc).
#pragma once

#include <string>

namespace spinflate::output {

/// The current time, UTC, ISO 8601 to the second: "2026-12-22T07:58:03Z".
std::string utc_now();

}  // namespace spinflate::output
