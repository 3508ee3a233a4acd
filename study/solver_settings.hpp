// The solver settings a result was computed with, as one line for the result file (issue #14:
// every tolerance a number depends on is in the file that holds the number).
#pragma once

#include <string>

#include "modal/free_vibration.hpp"
#include "modal/sweep/operating_point.hpp"

namespace spinflate::study {

/// "lanczos (krylov): modes 10, tolerance 1e-10, shift sigma auto, rigid tolerance 1e-09, ..."
std::string describe(const modal::FreeVibrationOptions& o);

/// "statics: Newton tolerance 1e-09, ...; eigen: krylov, roots 15, Arnoldi tolerance 1e-12, ..."
std::string describe(const modal::OperatingPointOptions& o);

}  // namespace spinflate::study
