// The run report (tools/tpn/report.hpp) as a reader sees it: made by a real `tpn run` of the quick
// case (0.1 + 0.1 revolutions, about 5 s on 2 cores, so no committed fixture is needed) and
// rendered by real headless Chromium (page_check.hpp). Fails on any console message, any resource
// from outside the page, and any figure missing or blank on the screenshot. The checker itself is
// tested on hand-made pages with deliberate faults, so that a pass means something.
//
// Chromium is Debian's /usr/bin/chromium (tools/install_deps.sh installs it; `make test` runs that
// script) or $TPN_CHROMIUM. Without it these tests fail, saying so: they never pass silently.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "page_check.hpp"
#include "support/sanitizers.hpp"

namespace tpn::browser {
namespace {

namespace fs = std::filesystem;

std::string Joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += "\n  " + line;
  return text;
}

bool Contains(const std::vector<std::string>& problems, const std::string& piece) {
  for (const std::string& p : problems)
    if (p.find(piece) != std::string::npos) return true;
  return false;
}

// <build>/tests-tmp/browser/<Suite>.<Test>, emptied first; kept when the test fails (with the
// page, screenshot.png and chromium.log, for a look), removed when it passes.
class BrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(TPN_BINARY_DIR) / "tests-tmp" / "browser" /
           (std::string(info->test_suite_name()) + "." + info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    chromium_ = ChromiumPath();
  }
  void TearDown() override {
    if (HasFailure())
      std::fprintf(stderr, "kept for inspection: %s\n", dir_.c_str());
    else
      fs::remove_all(dir_);
  }
  [[nodiscard]] bool HaveChromium() const { return ::access(chromium_.c_str(), X_OK) == 0; }
  [[nodiscard]] std::string MissingChromium() const {
    return "Chromium not found at " + chromium_.string() +
           ": install it with tools/install_deps.sh (`make test` does), or point TPN_CHROMIUM at "
           "a Chromium or Chrome binary";
  }
  fs::path Write(const std::string& name, const std::string& text) const {
    std::ofstream(dir_ / name, std::ios::binary) << text;
    return dir_ / name;
  }

  fs::path dir_;
  fs::path chromium_;
};

using ReportInChromium = BrowserTest;
using PageCheck = BrowserTest;

TEST_F(ReportInChromium, RealRunShowsEveryPlotWithoutConsoleMessages) {
  if (tpn::testing::kSanitizedBuild) {
    GTEST_SKIP() << "5 s in Release; TpnCli.RunTwoWay* and TpnCli.ReportRemakesThePage* run and "
                    "report under the sanitizers, and the page checks here need no run";
  }
  ASSERT_TRUE(HaveChromium()) << MissingChromium();
  const auto t0 = std::chrono::steady_clock::now();
  const fs::path out = dir_ / "run";
  const std::string run = std::string("'") + TPN_EXECUTABLE + "' run '" + TPN_SOURCE_DIR +
                          "/data/cases/quick_70kmh.toml' --revolutions 0.1 "
                          "--settle-revolutions 0.1 --spl-map --out '" +
                          out.string() + "' >'" + (dir_ / "run.log").string() + "' 2>&1";
  ASSERT_EQ(std::system(run.c_str()), 0) << "tpn run failed; see " << dir_ / "run.log";
  ASSERT_TRUE(fs::exists(out / "report.html"));
  const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  const Render render = RenderPage(chromium_, out / "report.html", dir_ / "chromium");
  const std::vector<std::string> problems =
      PageProblems(render, {"spectra", "spl-map", "footprint", "forces"});
  EXPECT_TRUE(problems.empty()) << "report.html in Chromium:" << Joined(problems);
  // Two plots each in the footprint (patch, contact area) and forces (Fz; Fx and Fy) figures.
  ASSERT_TRUE(render.layout.is_object());
  for (const auto& figure : render.layout["figures"]) {
    const std::size_t expected = figure["id"] == "footprint" || figure["id"] == "forces" ? 2 : 1;
    EXPECT_EQ(figure["plots"].size(), expected) << figure["id"];
  }
  std::printf("[ timing   ] tpn run %.1f s, Chromium %.1f s\n", run_s, render.seconds);
}

TEST_F(PageCheck, CatchesConsoleErrorsExternalResourcesAndDuplicateIds) {
  ASSERT_TRUE(HaveChromium()) << MissingChromium();
  const fs::path page = Write("faulty.html", R"html(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>checker test</title></head><body>
<figure id="good"><svg xmlns="http://www.w3.org/2000/svg" width="300" height="200">
<defs><linearGradient id="ramp"><stop offset="0" stop-color="#440154"/>
<stop offset="1" stop-color="#fde725"/></linearGradient></defs>
<rect width="300" height="200" fill="#ffffff"/><rect x="20" y="20" width="260" height="80"
fill="url(#ramp)"/><circle cx="150" cy="150" r="40" fill="#e15759"/></svg></figure>
<p id="twice">one</p><p id="twice">two</p>
<img src="missing.png" alt="">
<script>console.error("deliberate error for the checker's own test"); notDefinedAnywhere();</script>
</body></html>
)html");
  const std::vector<std::string> problems =
      PageProblems(RenderPage(chromium_, page, dir_ / "chromium"), {"good"});
  EXPECT_TRUE(
      Contains(problems, "console message: \"deliberate error for the checker's own test\""))
      << Joined(problems);
  EXPECT_TRUE(Contains(problems, "Uncaught ReferenceError: notDefinedAnywhere"))
      << Joined(problems);
  EXPECT_TRUE(Contains(problems, "references an external resource: <img src=\"missing.png\""))
      << Joined(problems);
  EXPECT_TRUE(Contains(problems, "duplicate element id: twice")) << Joined(problems);
  EXPECT_FALSE(Contains(problems, "figure 'good'")) << Joined(problems);
  EXPECT_EQ(problems.size(), 4u) << Joined(problems);
}

TEST_F(PageCheck, CatchesBlankTinyAndMissingPlots) {
  ASSERT_TRUE(HaveChromium()) << MissingChromium();
  const std::string coloured =
      R"(<rect width="300" height="200" fill="#ffffff"/><path d="M20,180H280M20,20V180"
stroke="#333"/><rect x="40" y="60" width="60" height="120" fill="#4e79a7"/>
<circle cx="200" cy="110" r="50" fill="#f28e2b"/>)";
  const std::string svg = R"(<svg xmlns="http://www.w3.org/2000/svg" width="300" height="200")";
  const fs::path page = Write(
      "blank.html",
      "<!DOCTYPE html>\n<html lang=\"en\"><head>"
      "<meta charset=\"utf-8\"><title>checker test</title></head><body>\n"
      "<figure id=\"good\">" +
          svg + ">" + coloured +
          "</svg></figure>\n"
          "<figure id=\"blank\">" +
          svg +
          "><rect width=\"300\" height=\"200\" fill=\"#ffffff\"/>"
          "</svg></figure>\n"
          "<figure id=\"axes-only\">" +
          svg +
          "><rect width=\"300\" height=\"200\" fill=\"#fff\"/>"
          "<path d=\"M20,180H280M20,20V180\" stroke=\"#333\"/><text x=\"40\" y=\"40\">title</text>"
          "</svg></figure>\n"
          "<figure id=\"hidden\">" +
          svg + " style=\"visibility: hidden\">" + coloured +
          "</svg></figure>\n"
          "<figure id=\"tiny\"><svg xmlns=\"http://www.w3.org/2000/svg\" width=\"12\" "
          "height=\"12\">"
          "<rect width=\"12\" height=\"12\" fill=\"#e15759\"/></svg></figure>\n"
          "<figure id=\"no-plot\"><p>words only</p></figure>\n</body></html>\n");
  const std::vector<std::string> problems =
      PageProblems(RenderPage(chromium_, page, dir_ / "chromium"),
                   {"good", "blank", "axes-only", "hidden", "tiny", "no-plot", "absent"});
  EXPECT_TRUE(Contains(problems,
                       "figure 'blank', plot 1: its 300 × 200 px are one uniform colour "
                       "#ffffff"))
      << Joined(problems);
  EXPECT_TRUE(Contains(problems, "figure 'axes-only', plot 1: it looks empty")) << Joined(problems);
  EXPECT_TRUE(Contains(problems, "figure 'hidden', plot 1: its 300 × 200 px are one uniform"))
      << Joined(problems);
  EXPECT_TRUE(Contains(problems, "figure 'tiny', plot 1: its box is 12 × 12 px"))
      << Joined(problems);
  EXPECT_TRUE(Contains(problems, "figure 'no-plot' has no plot")) << Joined(problems);
  EXPECT_TRUE(Contains(problems, "figure 'absent' is missing")) << Joined(problems);
  EXPECT_FALSE(Contains(problems, "figure 'good'")) << Joined(problems);
  EXPECT_EQ(problems.size(), 6u) << Joined(problems);
}

}  // namespace
}  // namespace tpn::browser
