# Command-line behaviour of the mimicface executable: exit codes, usage errors, outputs.
set(mf $<TARGET_FILE:mimicface>)
set(samples ${PROJECT_SOURCE_DIR}/assets/samples)

add_test(NAME cli.help COMMAND ${mf} --help)
set_tests_properties(cli.help PROPERTIES PASS_REGULAR_EXPRESSION "fit-curve.*bench")
