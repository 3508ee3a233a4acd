# The MPI task farm gives the same file as the threaded run (issue #4): `mpirun -np 2 spinflate-mpi`
# against `spinflate` on a 3-line grid, /sweep and /mesh compared dataset by dataset; and the
# same for the points of a stability map.
spinflate_test(test_sweep_serialize SOURCES test_sweep_serialize.cpp LIBS spinflate_sweep)

if(NOT SPINFLATE_HAVE_MPI)
  return()
endif()
find_program(SPINFLATE_MPIEXEC NAMES mpirun mpiexec)
execute_process(COMMAND /usr/bin/python3 -c "import h5py, numpy" RESULT_VARIABLE mpi_py_rc OUTPUT_QUIET ERROR_QUIET)
if(NOT SPINFLATE_MPIEXEC OR NOT mpi_py_rc EQUAL 0)
  message(STATUS "MPI sweep test: mpirun or /usr/bin/python3 with h5py missing, skipped")
  return()
endif()
set(mpi_dir ${CMAKE_CURRENT_BINARY_DIR}/run)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep_test.cmake @ONLY CONTENT [=[
file(REMOVE_RECURSE "@mpi_dir@")
file(MAKE_DIRECTORY "@mpi_dir@")
execute_process(COMMAND "$<TARGET_FILE:spinflate>" run "@CMAKE_CURRENT_SOURCE_DIR@/mpi_sweep.yaml" -o "@mpi_dir@/threads.h5"
                RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "spinflate run failed (${rc})")
endif()
execute_process(COMMAND "@SPINFLATE_MPIEXEC@" -np 2 --oversubscribe "$<TARGET_FILE:spinflate-mpi>" run
                        "@CMAKE_CURRENT_SOURCE_DIR@/mpi_sweep.yaml" -o "@mpi_dir@/mpi.h5"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mpirun spinflate-mpi failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND /usr/bin/python3 "@CMAKE_CURRENT_SOURCE_DIR@/compare_sweeps.py" "@mpi_dir@/threads.h5" "@mpi_dir@/mpi.h5"
                RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the MPI result differs from the threaded one")
endif()
]=])
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep_test_$<CONFIG>.cmake
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep_test.cmake)
add_test(NAME mpi_sweep_matches_threads
         COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_BINARY_DIR}/mpi_sweep_test_$<CONFIG>.cmake)
set_tests_properties(mpi_sweep_matches_threads PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")

# The stability map's points over 2 ranks give the same /stability_map as one process on threads
# (each point is computed exactly as it would be alone; tests/mpi/mpi_map.yaml, ~25 s).
set(mpi_map_dir ${CMAKE_CURRENT_BINARY_DIR}/run_map)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/mpi_map_test.cmake @ONLY CONTENT [=[
file(REMOVE_RECURSE "@mpi_map_dir@")
file(MAKE_DIRECTORY "@mpi_map_dir@/threads" "@mpi_map_dir@/mpi")
execute_process(COMMAND "$<TARGET_FILE:spinflate>" run "@CMAKE_CURRENT_SOURCE_DIR@/mpi_map.yaml"
                        -o "@mpi_map_dir@/threads/map.h5" RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "spinflate run failed (${rc})")
endif()
execute_process(COMMAND "@SPINFLATE_MPIEXEC@" -np 2 --oversubscribe "$<TARGET_FILE:spinflate-mpi>" run
                        "@CMAKE_CURRENT_SOURCE_DIR@/mpi_map.yaml" -o "@mpi_map_dir@/mpi/map.h5"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mpirun spinflate-mpi failed (${rc}):\n${out}\n${err}")
endif()
foreach(f map.point1.h5 map.point2.h5 map.point1.log map.point2.ramp1.h5)
  if(NOT EXISTS "@mpi_map_dir@/mpi/${f}")
    message(FATAL_ERROR "the MPI run did not write ${f}")
  endif()
endforeach()
execute_process(COMMAND /usr/bin/python3 "@CMAKE_CURRENT_SOURCE_DIR@/compare_sweeps.py" "@mpi_map_dir@/threads/map.h5"
                        "@mpi_map_dir@/mpi/map.h5" stability_map RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the MPI map differs from the threaded one")
endif()
]=])
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/mpi_map_test_$<CONFIG>.cmake
     INPUT ${CMAKE_CURRENT_BINARY_DIR}/mpi_map_test.cmake)
add_test(NAME mpi_map_matches_threads
         COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_BINARY_DIR}/mpi_map_test_$<CONFIG>.cmake)
set_tests_properties(mpi_map_matches_threads PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1")
