# Install this build into a scratch prefix, then build and run a consumer project against it
# (find_package(spinflate), spinflate::study), and run the installed program (issue #14).
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
set(consumer_build ${CMAKE_CURRENT_BINARY_DIR}/consumer)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/install_consumer_test.cmake @ONLY CONTENT [=[
file(REMOVE_RECURSE "@prefix@" "@consumer_build@")
execute_process(COMMAND "@CMAKE_COMMAND@" --install "@PROJECT_BINARY_DIR@" --prefix "@prefix@"
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc}): ${err}")
endif()
foreach(f bin/spinflate include/spinflate/study/run_scenario.hpp lib/cmake/spinflate/spinflateConfig.cmake
          share/spinflate/scenarios/free_tube.yaml)
  if(NOT EXISTS "@prefix@/${f}")
    message(FATAL_ERROR "not installed: ${f}")
  endif()
endforeach()
execute_process(COMMAND "@CMAKE_COMMAND@" -S "@CMAKE_CURRENT_SOURCE_DIR@/consumer" -B "@consumer_build@" -G Ninja
                        -DCMAKE_BUILD_TYPE=Release "-DCMAKE_PREFIX_PATH=@prefix@"
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "configuring the consumer failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND "@CMAKE_COMMAND@" --build "@consumer_build@" RESULT_VARIABLE rc OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "building the consumer failed (${rc}):\n${out}\n${err}")
endif()
execute_process(COMMAND "@consumer_build@/consumer" "@consumer_build@/consumer.h5" RESULT_VARIABLE rc
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "first elastic frequency")
  message(FATAL_ERROR "the consumer failed (${rc}): ${out} ${err}")
endif()
message(STATUS "consumer: ${out}")
execute_process(COMMAND "@prefix@/bin/spinflate" --version RESULT_VARIABLE rc OUTPUT_VARIABLE version)
if(NOT rc EQUAL 0 OR NOT version MATCHES "@PROJECT_VERSION@")
  message(FATAL_ERROR "the installed spinflate --version failed (${rc}): ${version}")
endif()
]=])
add_test(NAME install_consumer COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_BINARY_DIR}/install_consumer_test.cmake)
set_tests_properties(install_consumer PROPERTIES LABELS unit TIMEOUT 600)
