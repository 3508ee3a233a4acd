// The solver settings a result was computed with, as one line for the result file (issue #14:
// every tolerance a number depends on is in the file that holds the number).
#pragma once

#include <string>

#include "modal/free_vibration.hpp"
#include "modal/sweep/operating_point.hpp"

namespace spinflate::study {

/// "lanczos (krylov): modes 10, tolerance 1e-10, shift sigma auto, rigid tolerance 1e-09, ..."
std::string describe(const modal::FreeVibrationOptions& o);

/// "BLAS OpenBLAS 0.3.21 …; sparse_lu auto (UMFPACK from 2000 rows, the BLAS being optimized;
/// KLU below); cholesky auto (…)": the root attribute `linear_algebra` of every result file.
std::string describe_linear_algebra(const model::SolverChoices& c);

/// "statics: Newton tolerance 1e-09, ...; eigen: krylov, roots 15, Arnoldi tolerance 1e-12, ..."
std::string describe(const modal::OperatingPointOptions& o);

}  // namespace spinflate::study
