skitter_add_test(skitter_cli_tests SOURCES args_test.cpp DEPENDS skitter::cli)
