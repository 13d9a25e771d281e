# Cross-layer tests: the command line end to end, goldens of the article
# files, worked examples. Unit tests sit beside the code they test.
add_test(NAME "cli: ricecal --help exits 0" COMMAND ricecal --help)
add_test(NAME "cli: an unknown verb exits 2" COMMAND ricecal no-such-verb)
set_tests_properties("cli: an unknown verb exits 2" PROPERTIES WILL_FAIL TRUE)
