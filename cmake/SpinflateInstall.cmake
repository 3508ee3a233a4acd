# Installation: the libraries as a CMake package (find_package(spinflate) → spinflate::study,
# spinflate::core, …), their headers under include/spinflate/ (included as "study/run_scenario.hpp"
# or <spinflate/study/run_scenario.hpp>), the programs, the shipped scenarios and the Python
# module. docs/install.md; tests/install builds a consumer against an installed prefix.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(spinflate_libraries spinflate_warnings spinflate_body spinflate_linalg spinflate_core spinflate_scenario
    spinflate_output spinflate_dae spinflate_multibody_dae spinflate_integrators spinflate_transient
    spinflate_tracking spinflate_constrained_eigen spinflate_modal spinflate_sweep spinflate_study)
if(SPINFLATE_HAVE_MPI)
  list(APPEND spinflate_libraries spinflate_sweep_mpi spinflate_study_mpi)
endif()
foreach(t IN LISTS spinflate_libraries)
  string(REPLACE "spinflate_" "" short ${t})
  set_target_properties(${t} PROPERTIES EXPORT_NAME ${short})
  add_library(spinflate::${short} ALIAS ${t})
  # Built with -march=native, the libraries' Eigen types are laid out for this machine's vector
  # width; a consumer must compile the same way or fixed-size Eigen members disagree in alignment.
  if(SPINFLATE_NATIVE AND NOT short STREQUAL "warnings")
    set_property(TARGET ${t} APPEND PROPERTY INTERFACE_COMPILE_OPTIONS $<INSTALL_INTERFACE:-march=native>)
  endif()
endforeach()

install(TARGETS ${spinflate_libraries} EXPORT spinflateTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spinflate)
install(DIRECTORY core integrators modal study DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/spinflate
        FILES_MATCHING PATTERN "*.hpp")
install(TARGETS spinflate RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
if(TARGET spinflate-mpi)
  install(TARGETS spinflate-mpi RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
install(DIRECTORY scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/spinflate)
install(PROGRAMS tools/plot_campbell.py tools/plot_modes.py tools/plot_onset.py tools/plot_stability_map.py
                 tools/plot_transient.py tools/plot_common.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/spinflate/tools)
if(TARGET spinflate_python)
  set(SPINFLATE_PYTHON_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/python3/dist-packages CACHE STRING
      "Where the Python package spinflate is installed, relative to the prefix")
  install(TARGETS spinflate_python LIBRARY DESTINATION ${SPINFLATE_PYTHON_INSTALL_DIR}/spinflate)
  install(FILES python/spinflate/__init__.py DESTINATION ${SPINFLATE_PYTHON_INSTALL_DIR}/spinflate)
endif()

set(config_dir ${CMAKE_INSTALL_LIBDIR}/cmake/spinflate)
install(EXPORT spinflateTargets NAMESPACE spinflate:: DESTINATION ${config_dir})
configure_package_config_file(cmake/spinflateConfig.cmake.in ${PROJECT_BINARY_DIR}/spinflateConfig.cmake
                              INSTALL_DESTINATION ${config_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/spinflateConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/spinflateConfig.cmake ${PROJECT_BINARY_DIR}/spinflateConfigVersion.cmake
              cmake/FindSuiteSparseKLU.cmake
        DESTINATION ${config_dir})
