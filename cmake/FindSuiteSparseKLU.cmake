# FindSuiteSparseKLU — locate SuiteSparse's KLU sparse LU and the libraries it needs, and
# UMFPACK and CHOLMOD (multifrontal LU and supernodal Cholesky, the same package).
# SuiteSparse 5.12 (Debian 12) ships no CMake package configuration, hence this module.
#
# Defines the imported targets SuiteSparse::KLU, ::UMFPACK and ::CHOLMOD and the variables
#   SuiteSparseKLU_FOUND, SuiteSparseKLU_INCLUDE_DIR, SuiteSparseKLU_LIBRARIES.
find_path(SuiteSparseKLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse)
find_library(SuiteSparseKLU_klu_LIBRARY klu)
find_library(SuiteSparseKLU_amd_LIBRARY amd)
find_library(SuiteSparseKLU_colamd_LIBRARY colamd)
find_library(SuiteSparseKLU_btf_LIBRARY btf)
find_library(SuiteSparseKLU_config_LIBRARY suitesparseconfig)
find_library(SuiteSparseKLU_cholmod_LIBRARY cholmod)
find_library(SuiteSparseKLU_umfpack_LIBRARY umfpack)

include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(SuiteSparseKLU
  REQUIRED_VARS SuiteSparseKLU_INCLUDE_DIR SuiteSparseKLU_klu_LIBRARY SuiteSparseKLU_amd_LIBRARY
                SuiteSparseKLU_colamd_LIBRARY SuiteSparseKLU_btf_LIBRARY SuiteSparseKLU_config_LIBRARY
                SuiteSparseKLU_cholmod_LIBRARY SuiteSparseKLU_umfpack_LIBRARY)

if(SuiteSparseKLU_FOUND)
  set(SuiteSparseKLU_LIBRARIES ${SuiteSparseKLU_klu_LIBRARY} ${SuiteSparseKLU_amd_LIBRARY}
      ${SuiteSparseKLU_colamd_LIBRARY} ${SuiteSparseKLU_btf_LIBRARY} ${SuiteSparseKLU_config_LIBRARY})
  if(NOT TARGET SuiteSparse::KLU)
    add_library(SuiteSparse::KLU INTERFACE IMPORTED)
    set_target_properties(SuiteSparse::KLU PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparseKLU_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "${SuiteSparseKLU_LIBRARIES}")
  endif()
  if(NOT TARGET SuiteSparse::UMFPACK)
    add_library(SuiteSparse::UMFPACK INTERFACE IMPORTED)
    set_target_properties(SuiteSparse::UMFPACK PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparseKLU_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "${SuiteSparseKLU_umfpack_LIBRARY};${SuiteSparseKLU_amd_LIBRARY};${SuiteSparseKLU_config_LIBRARY}")
  endif()
  if(NOT TARGET SuiteSparse::CHOLMOD)
    add_library(SuiteSparse::CHOLMOD INTERFACE IMPORTED)
    set_target_properties(SuiteSparse::CHOLMOD PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${SuiteSparseKLU_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "${SuiteSparseKLU_cholmod_LIBRARY};${SuiteSparseKLU_config_LIBRARY}")
  endif()
endif()
mark_as_advanced(SuiteSparseKLU_INCLUDE_DIR SuiteSparseKLU_klu_LIBRARY SuiteSparseKLU_amd_LIBRARY
                 SuiteSparseKLU_colamd_LIBRARY SuiteSparseKLU_btf_LIBRARY SuiteSparseKLU_config_LIBRARY
                 SuiteSparseKLU_cholmod_LIBRARY SuiteSparseKLU_umfpack_LIBRARY)
