# Tests mirror the tree: unit/<module>, verification (analytic solutions), validation (thesis data);
# browser: the HTML report rendered in headless Chromium; fuzz: the readers of user files, fuzzed
# (`make fuzz`) and replayed over their corpus.
add_subdirectory(unit)
add_subdirectory(verification)
add_subdirectory(validation)
add_subdirectory(browser)
add_subdirectory(fuzz)
