spinflate_test(test_cli SOURCES test_cli.cpp LIBS spinflate_app)
target_compile_definitions(test_cli PRIVATE SPINFLATE_BINARY="$<TARGET_FILE:spinflate>")
add_dependencies(test_cli spinflate)
