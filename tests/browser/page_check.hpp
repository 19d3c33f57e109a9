// Rendering an HTML page in real headless Chromium and checking what a reader would see: no
// console message, nothing loaded or referenced from outside the page, every expected <figure>
// present with plots that have a size, lie on the screenshot and show coloured content.
//
// One Chromium run per page: a copy of the page with a measuring script appended (the boxes of
// every figure and of the <svg> plots in it, the page size, the resources it references or loaded,
// duplicate ids) is loaded from file://, and Chromium writes both the DOM after that script
// (--dump-dom, where the script left its results) and a screenshot at device scale 1, so CSS
// pixels are screenshot pixels. Console messages come from Chromium's log on stderr
// (--enable-logging=stderr: "INFO:CONSOLE… \"message\", source: …"), which prints every level
// alike; the pages under test have no script of their own, so every message counts as an error.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "png_image.hpp"

namespace tpn::browser {

// The Chromium to use: $TPN_CHROMIUM if set, else Debian's /usr/bin/chromium.
std::filesystem::path ChromiumPath();

struct Render {
  int exit_status = -1;
  std::string log;                   // Chromium's stderr
  std::vector<std::string> console;  // the console messages in it, as Chromium wrote them
  nlohmann::json layout;             // the measuring script's results (null if it did not run)
  RgbImage screenshot;
  double seconds = 0;  // wall time of the Chromium run
};

// The viewport: wide enough for the report's 1120 px column, tall enough for the whole report
// (about 5 000 px) so that one screenshot holds every figure.
inline constexpr int kWindowWidth = 1280;
inline constexpr int kWindowHeight = 8000;

// Renders `page` with `chromium` (work files — the measured copy next to the page, so that its
// relative links stay the same, the profile, DOM, log and screenshot.png — in `work_dir`).
// Throws std::runtime_error if Chromium cannot be started or its screenshot cannot be decoded.
Render RenderPage(const std::filesystem::path& chromium, const std::filesystem::path& page,
                  const std::filesystem::path& work_dir);

// What is wrong with the rendered page, one line each; empty when it passes. A plot passes when
// its box is at least 40 × 40 px, lies on the screenshot, and at least 0.5 % of its pixels are
// coloured (channel spread > 48: the data — bars, lines, colour maps — as opposed to the white
// background and the grey axes and text) with at least 16 distinct colours in the box.
std::vector<std::string> PageProblems(const Render& render,
                                      const std::vector<std::string>& figure_ids);

}  // namespace tpn::browser
