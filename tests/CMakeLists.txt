# Tests mirror the tree: unit/<module>, verification (analytic solutions), validation (thesis data);
# browser: the HTML report rendered in headless Chromium.
add_subdirectory(unit)
add_subdirectory(verification)
add_subdirectory(validation)
add_subdirectory(browser)
