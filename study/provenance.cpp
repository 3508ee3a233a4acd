#include "study/provenance.hpp"

#include <Eigen/Core>
#include <hdf5.h>
#include <klu.h>
#include <sundials/sundials_config.h>

namespace spinflate::study {

std::string git_revision() {
  return
#include "git_revision.inc"
      ;
}

std::string build_description() {
  return std::string(SPINFLATE_BUILD_TYPE) + "; " + SPINFLATE_COMPILER + "; " + SPINFLATE_BUILD_FLAGS;
}

std::string dependency_versions() {
  auto n = [](int v) { return std::to_string(v); };
  return "Eigen " + n(EIGEN_WORLD_VERSION) + "." + n(EIGEN_MAJOR_VERSION) + "." + n(EIGEN_MINOR_VERSION) +
         ", SUNDIALS " + SUNDIALS_VERSION + ", KLU " + n(KLU_MAIN_VERSION) + "." + n(KLU_SUB_VERSION) + "." +
         n(KLU_SUBSUB_VERSION) + ", HDF5 " + n(H5_VERS_MAJOR) + "." + n(H5_VERS_MINOR) + "." + n(H5_VERS_RELEASE) +
         ", yaml-cpp " + SPINFLATE_YAML_CPP_VERSION + ", Spectra " + SPINFLATE_SPECTRA_VERSION;
}

}  // namespace spinflate::study
