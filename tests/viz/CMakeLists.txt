# ParaView's XDMF readers on the files spinflate writes (xdmf_readers.py). Needs ParaView's
# pvbatch (Debian: paraview, python3-paraview; tools/install-deps.sh installs them), which carries
# VTK's vtkXdmf3Reader and vtkXdmfReader; skipped with a message where it is missing.
if(SPINFLATE_SANITIZE)  # a reader check, not a memory check: the release build runs it
  return()
endif()
find_program(SPINFLATE_PVBATCH pvbatch)
if(NOT SPINFLATE_PVBATCH)
  message(STATUS "XDMF reader test: pvbatch not found (apt-get install paraview python3-paraview), skipped")
  return()
endif()
add_test(NAME xdmf_readers
         COMMAND ${SPINFLATE_PVBATCH} ${CMAKE_CURRENT_SOURCE_DIR}/xdmf_readers.py $<TARGET_FILE:spinflate>
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/xdmf_readers)
set_tests_properties(xdmf_readers PROPERTIES LABELS unit TIMEOUT 300 FAIL_REGULAR_EXPRESSION "FAIL:")
