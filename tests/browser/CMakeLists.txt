# tpn's HTML pages rendered by a real headless browser (Chromium; tools/install_deps.sh installs
# Debian's `chromium`). Label "browser"; ctest names start with "browser.". The PNG screenshots are
# decoded with zlib.
find_package(ZLIB REQUIRED)
tpn_add_gtest(NAME browser_report
  SOURCES
    report_browser_test.cpp
    page_check.cpp
    png_image.cpp
  DEPS ZLIB::ZLIB nlohmann_json::nlohmann_json fmt::fmt
  LABELS browser
  PREFIX browser.)
target_compile_definitions(browser_report PRIVATE TPN_EXECUTABLE="$<TARGET_FILE:tpn>")
add_dependencies(browser_report tpn)
