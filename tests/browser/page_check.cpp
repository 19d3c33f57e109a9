#include "page_check.hpp"

#include <fmt/format.h>
#include <sys/wait.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <unordered_set>

namespace tpn::browser {
namespace {

namespace fs = std::filesystem;

// Appended before </body>: measures after layout (getBoundingClientRect forces it) and leaves the
// results as JSON in a <pre> that --dump-dom prints. It measures before adding the <pre>, so the
// boxes are those of the page as it is. No console output of its own.
constexpr const char* kMeasuringScript = R"js(<script>
(() => {
  const box = (e) => {
    const r = e.getBoundingClientRect();
    return {x: r.left + window.scrollX, y: r.top + window.scrollY, width: r.width, height: r.height};
  };
  const references = [];
  for (const e of document.querySelectorAll('[src], [srcset], link[href], object[data], iframe, embed'))
    references.push(e.outerHTML.slice(0, 120));
  for (const e of document.querySelectorAll('use, image, feImage')) {
    const href = e.getAttribute('href') || e.getAttribute('xlink:href');
    if (href && !href.startsWith('#')) references.push(e.outerHTML.slice(0, 120));
  }
  const seen = new Set(), duplicate_ids = [];
  for (const e of document.querySelectorAll('[id]')) {
    if (seen.has(e.id)) duplicate_ids.push(e.id);
    seen.add(e.id);
  }
  const out = {
    width: document.documentElement.scrollWidth,
    height: document.documentElement.scrollHeight,
    figures: [...document.querySelectorAll('figure')].map(
        (f) => ({id: f.id, box: box(f), plots: [...f.querySelectorAll('svg')].map(box)})),
    references,
    loaded: performance.getEntriesByType('resource').map((e) => e.name),
    duplicate_ids,
  };
  const pre = document.createElement('pre');
  pre.id = 'tpn-page-check';
  pre.textContent = JSON.stringify(out);
  document.body.appendChild(pre);
})();
</script>
)js";

std::string ReadText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A file:// URL of an absolute path, percent-encoding everything but unreserved characters.
std::string FileUrl(const fs::path& path) {
  std::string url = "file://";
  for (const unsigned char c : fs::absolute(path).lexically_normal().string()) {
    if (std::isalnum(c) || c == '/' || c == '-' || c == '.' || c == '_' || c == '~')
      url += static_cast<char>(c);
    else
      url += fmt::format("%{:02X}", c);
  }
  return url;
}

std::string ShellQuote(const std::string& s) {
  std::string q = "'";
  for (const char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

// The text content of <pre id="tpn-page-check">, unescaped (a serialised text node escapes only
// &, < and >), parsed; null if the script did not run.
nlohmann::json LayoutFromDom(const std::string& dom) {
  const std::string open = "<pre id=\"tpn-page-check\">";
  const std::size_t begin = dom.find(open);
  if (begin == std::string::npos) return nullptr;
  const std::size_t end = dom.find("</pre>", begin);
  std::string text = dom.substr(begin + open.size(), end - begin - open.size());
  std::string json;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text.compare(i, 5, "&amp;") == 0)
      json += '&', i += 4;
    else if (text.compare(i, 4, "&lt;") == 0)
      json += '<', i += 3;
    else if (text.compare(i, 4, "&gt;") == 0)
      json += '>', i += 3;
    else
      json += text[i];
  }
  return nlohmann::json::parse(json, nullptr, false);
}

std::vector<std::string> ConsoleMessages(const std::string& log) {
  std::vector<std::string> messages;
  std::stringstream lines(log);
  std::string line;
  while (std::getline(lines, line)) {
    const std::size_t at = line.find(":CONSOLE");
    if (at == std::string::npos) continue;
    const std::size_t text = line.find("] ", at);
    messages.push_back(text == std::string::npos ? line : line.substr(text + 2));
  }
  return messages;
}

// Empty if the plot's pixels show content; otherwise why not.
std::string BlankPlotProblem(const RgbImage& image, const nlohmann::json& box) {
  const int x0 = static_cast<int>(std::ceil(box["x"].get<double>()));
  const int y0 = static_cast<int>(std::ceil(box["y"].get<double>()));
  const int x1 = static_cast<int>(std::floor(box["x"].get<double>() + box["width"].get<double>()));
  const int y1 = static_cast<int>(std::floor(box["y"].get<double>() + box["height"].get<double>()));
  if (x1 - x0 < 40 || y1 - y0 < 40)
    return fmt::format("its box is {} × {} px, less than 40 × 40", x1 - x0, y1 - y0);
  if (x0 < 0 || y0 < 0 || x1 > image.width || y1 > image.height)
    return fmt::format("its box ({}, {})–({}, {}) px is not inside the {} × {} screenshot", x0, y0,
                       x1, y1, image.width, image.height);
  std::unordered_set<std::uint32_t> colours;
  std::size_t coloured = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) {
      const auto [r, g, b] = image.At(x, y);
      colours.insert((std::uint32_t{r} << 16) | (std::uint32_t{g} << 8) | b);
      if (std::max({r, g, b}) - std::min({r, g, b}) > 48) ++coloured;
    }
  }
  const double fraction =
      static_cast<double>(coloured) / (static_cast<double>(x1 - x0) * static_cast<double>(y1 - y0));
  if (colours.size() == 1)
    return fmt::format("its {} × {} px are one uniform colour #{:06x}", x1 - x0, y1 - y0,
                       *colours.begin());
  if (fraction < 0.005 || colours.size() < 16)
    return fmt::format(
        "it looks empty: {:.2f} % coloured pixels (≥ 0.5 % needed), {} colours "
        "(≥ 16 needed)",
        100 * fraction, colours.size());
  return {};
}

}  // namespace

fs::path ChromiumPath() {
  const char* chosen = std::getenv("TPN_CHROMIUM");
  return chosen != nullptr && *chosen != '\0' ? fs::path(chosen) : fs::path("/usr/bin/chromium");
}

Render RenderPage(const fs::path& chromium, const fs::path& page, const fs::path& work_dir) {
  fs::create_directories(work_dir);
  std::string html = ReadText(page);
  const std::size_t body_end = html.rfind("</body>");
  html.insert(body_end == std::string::npos ? html.size() : body_end, kMeasuringScript);
  const fs::path measured = page.parent_path() / (page.stem().string() + ".measured.html");
  std::ofstream(measured, std::ios::binary) << html;

  const fs::path screenshot = work_dir / "screenshot.png", dom = work_dir / "dom.html",
                 log = work_dir / "chromium.log";
  fs::remove(screenshot);
  // --no-sandbox: Chromium refuses to start as root with its sandbox (CI containers run as root),
  // and the page is our own file. The resolver rule fails every host name, so nothing can reach
  // the network even if a page asked to. A private profile lets tests run in parallel.
  const std::string command = fmt::format(
      "timeout 120 {} --headless --no-sandbox --disable-gpu --hide-scrollbars "
      "--force-device-scale-factor=1 --window-size={},{} --no-first-run --no-default-browser-check "
      "--disable-extensions --host-resolver-rules='MAP * ~NOTFOUND' --user-data-dir={} "
      "--enable-logging=stderr --v=0 --screenshot={} --dump-dom {} >{} 2>{}",
      ShellQuote(chromium.string()), kWindowWidth, kWindowHeight,
      ShellQuote((work_dir / "profile").string()), ShellQuote(screenshot.string()),
      ShellQuote(FileUrl(measured)), ShellQuote(dom.string()), ShellQuote(log.string()));
  const auto t0 = std::chrono::steady_clock::now();
  const int raw = std::system(command.c_str());
  Render r;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.exit_status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.log = ReadText(log);
  r.console = ConsoleMessages(r.log);
  r.layout = LayoutFromDom(ReadText(dom));
  fs::remove(measured);
  if (r.exit_status != 0 || !fs::exists(screenshot))
    throw std::runtime_error(fmt::format("{} exited with status {} and no screenshot; its log:\n{}",
                                         chromium.string(), r.exit_status, r.log));
  r.screenshot = ReadPng(screenshot);
  return r;
}

std::vector<std::string> PageProblems(const Render& render,
                                      const std::vector<std::string>& figure_ids) {
  std::vector<std::string> problems;
  for (const std::string& message : render.console)
    problems.push_back("console message: " + message);
  const nlohmann::json& layout = render.layout;
  if (!layout.is_object()) {
    problems.push_back("the measuring script left no results (a script error before it?)");
    return problems;
  }
  for (const auto& reference : layout["references"])
    problems.push_back("references an external resource: " + reference.get<std::string>());
  for (const auto& loaded : layout["loaded"])
    problems.push_back("loaded a resource: " + loaded.get<std::string>());
  for (const auto& id : layout["duplicate_ids"])
    problems.push_back("duplicate element id: " + id.get<std::string>());
  if (layout["width"].get<double>() > kWindowWidth)
    problems.push_back(fmt::format("the page is {} px wide, wider than the {} px window",
                                   layout["width"].get<double>(), kWindowWidth));
  if (layout["height"].get<double>() > render.screenshot.height)
    problems.push_back(fmt::format("the page is {} px tall, taller than the {} px screenshot",
                                   layout["height"].get<double>(), render.screenshot.height));
  for (const std::string& id : figure_ids) {
    const auto figure = std::find_if(layout["figures"].begin(), layout["figures"].end(),
                                     [&](const nlohmann::json& f) { return f["id"] == id; });
    if (figure == layout["figures"].end()) {
      problems.push_back(fmt::format("figure '{}' is missing", id));
      continue;
    }
    const nlohmann::json& plots = (*figure)["plots"];
    if (plots.empty()) problems.push_back(fmt::format("figure '{}' has no plot (<svg>)", id));
    for (std::size_t p = 0; p < plots.size(); ++p) {
      const std::string why = BlankPlotProblem(render.screenshot, plots[p]);
      if (!why.empty()) problems.push_back(fmt::format("figure '{}', plot {}: {}", id, p + 1, why));
    }
  }
  return problems;
}

}  // namespace tpn::browser
