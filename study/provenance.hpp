// What a result file records of the program that wrote it, beyond version and command line:
// the source revision, how it was built, the libraries it was built with, and when it ran
// (issue #14: a file should say which build made it, so a number can be traced and reproduced).
#pragma once

#include <string>

namespace spinflate::study {

/// The git commit the program was built from ("<40 hex digits>", with " (with uncommitted
/// changes)" when the tree differed from it; "unknown (...)" outside a checkout). Read at build
/// time, so it is that of the last build.
std::string git_revision();

/// "Release; GNU 12.2.0; -O3 -DNDEBUG -march=native ...": build type, compiler, flags.
std::string build_description();

/// "Eigen 3.4.0, SUNDIALS 6.4.1, KLU 1.3.9, HDF5 1.10.8, yaml-cpp 0.7.0, Spectra 1.0.1".
std::string dependency_versions();

}  // namespace spinflate::study
