#include "pavement/texture.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <fstream>
#include <optional>
#include <random>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "core/error.hpp"

namespace tpn::pavement {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBaseline_m = 0.1;           // ISO 13473-1 baseline length
constexpr double kSurfaceSpacing_m = 0.5e-3;  // sampling of MeanProfileDepth_m(Surface)

[[noreturn]] void ThrowInput(std::string key, std::string value, std::string problem,
                             std::string accepted) {
  throw core::InputError(
      core::ValueError(std::move(key), std::move(value), std::move(problem), std::move(accepted)));
}

// Dropouts (NaN) replaced by linear interpolation between the nearest valid samples, the ends
// held at the first/last valid value. Throws if no sample is valid.
std::vector<double> FillDropouts(const std::vector<double>& z) {
  std::vector<double> out = z;
  std::optional<std::size_t> previous;
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (std::isnan(out[i])) continue;
    const std::size_t from = previous ? *previous + 1 : 0;
    for (std::size_t k = from; k < i; ++k) {
      const double t =
          previous ? static_cast<double>(k - *previous) / static_cast<double>(i - *previous) : 1.0;
      out[k] = previous ? (1.0 - t) * out[*previous] + t * out[i] : out[i];
    }
    previous = i;
  }
  if (!previous)
    ThrowInput("profile", fmt::format("{} samples", z.size()), "every sample is a dropout (NaN)",
               "a profile with valid samples");
  for (std::size_t k = *previous + 1; k < out.size(); ++k) out[k] = out[*previous];
  return out;
}

// MSD of one baseline (samples [begin, begin + count)): the regression line removed, the mean
// of the two halves' peaks minus the mean level (0 after the regression, up to rounding).
double MeanSegmentDepth_m(const std::vector<double>& z, std::size_t begin, std::size_t count) {
  const double k_mean = 0.5 * static_cast<double>(count - 1);
  double z_mean = 0;
  for (std::size_t k = 0; k < count; ++k) z_mean += z[begin + k];
  z_mean /= static_cast<double>(count);
  double sxz = 0, sxx = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double dk = static_cast<double>(k) - k_mean;
    sxz += dk * (z[begin + k] - z_mean);
    sxx += dk * dk;
  }
  const double slope = sxz / sxx;
  const std::size_t half = count / 2;
  double peak[2] = {-HUGE_VAL, -HUGE_VAL};
  double level = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double r = z[begin + k] - z_mean - slope * (static_cast<double>(k) - k_mean);
    double& p = peak[k < half ? 0 : 1];
    p = std::max(p, r);
    level += r;
  }
  return 0.5 * (peak[0] + peak[1]) - level / static_cast<double>(count);
}

// The first violated rule of the options, if any.
std::optional<core::InputErrorInfo> FirstProblem(const GeneratedTextureOptions& o) {
  auto bad = [](const char* key, double value, const char* problem, const char* accepted) {
    return std::optional(core::ValueError(key, value, problem, accepted));
  };
  if (!(o.spacing_m > 0) || !std::isfinite(o.spacing_m))
    return bad("spacing_m", o.spacing_m, "not a positive spacing", "> 0 m");
  if (!(o.length_m >= kBaseline_m) || !std::isfinite(o.length_m))
    return bad("length_m", o.length_m, "shorter than one MPD baseline", "≥ 0.1 m");
  if (o.length_m / o.spacing_m > 1e8)
    return bad("length_m", o.length_m, "too many samples for the spacing", "≤ 10⁸ samples");
  if (!(o.mpd_m > 0) || !std::isfinite(o.mpd_m))
    return bad("mpd_m", o.mpd_m, "not a positive depth", "> 0 m");
  if (!(o.min_wavelength_m > 0) || !std::isfinite(o.min_wavelength_m))
    return bad("min_wavelength_m", o.min_wavelength_m, "not a positive wavelength", "> 0 m");
  if (!(o.max_wavelength_m > o.min_wavelength_m) || !std::isfinite(o.max_wavelength_m))
    return bad("max_wavelength_m", o.max_wavelength_m, "not above min_wavelength_m",
               "min_wavelength_m < max_wavelength_m");
  if (!std::isfinite(o.psd_exponent))
    return bad("psd_exponent", o.psd_exponent, "not finite", "a finite exponent (ISO 8608: 2)");
  const auto n = static_cast<std::int64_t>(std::llround(o.length_m / o.spacing_m));
  const double length = static_cast<double>(n) * o.spacing_m;
  const auto k_min = static_cast<std::int64_t>(std::ceil(length / o.max_wavelength_m));
  const auto k_max =
      std::min(static_cast<std::int64_t>(std::floor(length / o.min_wavelength_m)), (n - 1) / 2);
  if (std::max<std::int64_t>(k_min, 1) > k_max) {
    return bad("max_wavelength_m", o.max_wavelength_m,
               "no component fits the band (wavelengths from max(min_wavelength_m, 2·spacing_m) "
               "to min(max_wavelength_m, length_m))",
               "a band that holds at least one wavelength length_m/k");
  }
  return std::nullopt;
}

// Splits a CSV line at commas, each field trimmed of blanks.
std::vector<std::string> SplitFields(std::string_view line) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    std::string_view field = line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    const auto first = field.find_first_not_of(" \t");
    const auto last = field.find_last_not_of(" \t");
    fields.emplace_back(first == std::string_view::npos ? std::string_view{}
                                                        : field.substr(first, last - first + 1));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return fields;
}

// Lines of a texture file with their 1-based numbers, comments and blank lines dropped.
struct Line {
  int number;
  std::string text;
};

std::vector<Line> ReadLines(const std::filesystem::path& file) {
  auto fail = [&file](const char* problem) {
    core::InputErrorInfo info;
    info.file = file.string();
    info.problem = problem;
    info.accepted = "a texture CSV (formats in pavement/texture.hpp)";
    throw core::InputError(std::move(info));
  };
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) fail("file not found");
  std::ifstream in(file);
  if (!in) fail("cannot be read");
  std::vector<Line> lines;
  std::string text;
  for (int number = 1; std::getline(in, text); ++number) {
    if (!text.empty() && text.back() == '\r') text.pop_back();
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos || text[first] == '#') continue;
    lines.push_back({number, text});
  }
  return lines;
}

// The texture file reader: its path for the messages and one throw helper.
struct Reader {
  std::filesystem::path file;

  [[noreturn]] void Fail(int line, std::string key, std::string value, std::string problem,
                         std::string accepted) const {
    core::InputErrorInfo info =
        core::ValueError(std::move(key), std::move(value), std::move(problem), std::move(accepted));
    info.file = file.string();
    info.line = line;
    throw core::InputError(std::move(info));
  }

  // A field as a finite number in m (`scale` converts from the file's unit).
  double Number(const Line& line, const std::string& column, const std::string& field,
                double scale) const {
    if (field.empty()) Fail(line.number, column, "\"\"", "missing value", "a finite number");
    double value = 0;
    const char* end = field.data() + field.size();
    const auto [ptr, ec] = std::from_chars(field.data(), end, value);
    if (ec != std::errc() || ptr != end)
      Fail(line.number, column, "\"" + field + "\"", "not a number", "a finite number");
    if (!std::isfinite(value))
      Fail(line.number, column, field, "not a finite number", "a finite number");
    return value * scale;
  }

  Surface Profile(const std::vector<Line>& lines, const std::vector<std::string>& header,
                  double scale) const;
  Surface Grid(const std::vector<Line>& lines, const std::vector<std::string>& header) const;
};

Surface Reader::Profile(const std::vector<Line>& lines, const std::vector<std::string>& header,
                        double scale) const {
  std::vector<double> x, z;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const auto fields = SplitFields(lines[r].text);
    if (fields.size() != 2) {
      Fail(lines[r].number, "row", "\"" + lines[r].text + "\"",
           fmt::format("{} fields", fields.size()),
           fmt::format("2 fields: {},{}", header[0], header[1]));
    }
    x.push_back(Number(lines[r], header[0], fields[0], scale));
    z.push_back(Number(lines[r], header[1], fields[1], scale));
    const std::size_t i = x.size() - 1;
    if (i >= 1 && !(x[i] > x[i - 1])) {
      Fail(lines[r].number, header[0], fields[0],
           fmt::format("x not strictly increasing (previous row {} {})", header[0],
                       x[i - 1] / scale),
           "strictly increasing x");
    }
    if (i >= 2) {
      const double first = x[1] - x[0], step = x[i] - x[i - 1];
      if (std::abs(step - first) > 0.01 * first) {
        Fail(lines[r].number, header[0], fields[0],
             fmt::format("non-uniform spacing: step {:g}, first step {:g} ({})", step / scale,
                         first / scale, header[0]),
             "uniformly sampled x (each step within 1 % of the first)");
      }
    }
  }
  if (x.size() < 2) {
    Fail(lines[0].number, "rows", std::to_string(x.size()), "fewer than 2 data rows",
         "at least 2 rows of x,z after the header");
  }
  Surface s = Surface::FromProfile(std::move(x), std::move(z));
  s.SetSource(file.filename().string());
  return s;
}

Surface Reader::Grid(const std::vector<Line>& lines, const std::vector<std::string>& header) const {
  const bool mm = header[0] == "grid_z_mm";
  const double scale = mm ? 1e-3 : 1.0;
  const std::string dx_key = mm ? "dx_mm" : "dx_m", dy_key = mm ? "dy_mm" : "dy_m";
  const std::string form = fmt::format("{},{}=<dx>,{}=<dy>", header[0], dx_key, dy_key);
  double spacing[2] = {0, 0};
  if (header.size() != 3)
    Fail(lines[0].number, "header", "\"" + lines[0].text + "\"", "wrong grid header", form);
  for (int k = 0; k < 2; ++k) {
    const std::string& key = k == 0 ? dx_key : dy_key;
    const std::string& field = header[static_cast<std::size_t>(k) + 1];
    if (field.rfind(key + "=", 0) != 0)
      Fail(lines[0].number, "header", "\"" + field + "\"", "expected " + key + "=<spacing>", form);
    spacing[k] = Number(lines[0], key, field.substr(key.size() + 1), scale);
    if (!(spacing[k] > 0))
      Fail(lines[0].number, key, field.substr(key.size() + 1), "not positive", "a spacing > 0");
  }
  std::vector<std::vector<double>> rows;
  for (std::size_t r = 1; r < lines.size(); ++r) {
    const auto fields = SplitFields(lines[r].text);
    if (!rows.empty() && fields.size() != rows.front().size()) {
      Fail(lines[r].number, "row", fmt::format("{} values", fields.size()), "ragged grid",
           fmt::format("{} values per row, as in the first row", rows.front().size()));
    }
    std::vector<double> row;
    for (std::size_t j = 0; j < fields.size(); ++j)
      row.push_back(
          Number(lines[r], fmt::format("{} column {}", header[0], j + 1), fields[j], scale));
    rows.push_back(std::move(row));
  }
  if (rows.size() < 2 || rows.front().size() < 2) {
    Fail(lines[0].number, "grid",
         fmt::format("{} × {}", rows.size(), rows.empty() ? 0 : rows.front().size()),
         "too few values", "at least 2 rows of at least 2 values");
  }
  Eigen::MatrixXd z(static_cast<Eigen::Index>(rows.size()),
                    static_cast<Eigen::Index>(rows.front().size()));
  for (Eigen::Index i = 0; i < z.rows(); ++i)
    for (Eigen::Index j = 0; j < z.cols(); ++j)
      z(i, j) = rows[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  Surface s = Surface::FromGrid(spacing[0], spacing[1], std::move(z));
  s.SetSource(file.filename().string());
  return s;
}

}  // namespace

double MeanProfileDepth_m(const std::vector<double>& z_m, double spacing_m) {
  if (!(spacing_m > 0) || !std::isfinite(spacing_m))
    ThrowInput("spacing_m", fmt::format("{}", spacing_m), "not a positive spacing", "> 0 m");
  const auto per_baseline = static_cast<std::size_t>(std::llround(kBaseline_m / spacing_m));
  if (per_baseline < 2) {
    ThrowInput("spacing_m", fmt::format("{:g}", spacing_m), "coarser than half a baseline",
               "≤ 50 mm (ISO 13473-1 recommends ≤ 1 mm)");
  }
  const std::size_t baselines = z_m.size() / per_baseline;
  if (baselines == 0) {
    ThrowInput("profile", fmt::format("{} samples", z_m.size()), "shorter than one 100 mm baseline",
               fmt::format("≥ {} samples at {:g} mm", per_baseline, spacing_m * 1e3));
  }
  const std::vector<double> z = FillDropouts(z_m);
  double sum = 0;
  std::size_t used = 0;
  for (std::size_t b = 0; b < baselines; ++b) {
    const std::size_t begin = b * per_baseline;
    const auto dropouts =
        std::count_if(z_m.begin() + static_cast<std::ptrdiff_t>(begin),
                      z_m.begin() + static_cast<std::ptrdiff_t>(begin + per_baseline),
                      [](double v) { return std::isnan(v); });
    if (static_cast<double>(dropouts) > 0.1 * static_cast<double>(per_baseline)) continue;
    sum += MeanSegmentDepth_m(z, begin, per_baseline);
    ++used;
  }
  if (used == 0) {
    ThrowInput("profile", fmt::format("{} baselines", baselines),
               "every baseline has more than 10 % dropouts", "a baseline with ≤ 10 % NaN samples");
  }
  return sum / static_cast<double>(used);
}

double MeanProfileDepth_m(const Surface& surface, double length_m, double y_m) {
  if (surface.IsSmooth()) return 0.0;
  const auto n = static_cast<std::size_t>(std::llround(length_m / kSurfaceSpacing_m));
  std::vector<double> z(n);
  for (std::size_t i = 0; i < n; ++i)
    z[i] = surface.Height_m(static_cast<double>(i) * kSurfaceSpacing_m, y_m);
  return MeanProfileDepth_m(z, kSurfaceSpacing_m);
}

bool GeneratedTextureOptions::IsValid(std::string* why) const {
  const auto problem = FirstProblem(*this);
  if (problem && why) {
    *why = fmt::format("{} = {}: {}; accepted: {}", problem->key, problem->value, problem->problem,
                       problem->accepted);
  }
  return !problem;
}

std::vector<double> GenerateProfile_m(const GeneratedTextureOptions& options) {
  if (auto problem = FirstProblem(options)) throw core::InputError(std::move(*problem));
  const auto n = static_cast<std::int64_t>(std::llround(options.length_m / options.spacing_m));
  const double length = static_cast<double>(n) * options.spacing_m;
  const auto k_min = std::max<std::int64_t>(
      1, static_cast<std::int64_t>(std::ceil(length / options.max_wavelength_m)));
  const auto k_max = std::min(
      static_cast<std::int64_t>(std::floor(length / options.min_wavelength_m)), (n - 1) / 2);
  // cos and sin of 2π m / n, m = 0 … n − 1: component k at sample j needs m = k·j mod n, exact in
  // integers, so long profiles accumulate no phase error.
  std::vector<double> cos_table(static_cast<std::size_t>(n)), sin_table(cos_table.size());
  for (std::int64_t m = 0; m < n; ++m) {
    const double angle = 2.0 * kPi * static_cast<double>(m) / static_cast<double>(n);
    cos_table[static_cast<std::size_t>(m)] = std::cos(angle);
    sin_table[static_cast<std::size_t>(m)] = std::sin(angle);
  }
  std::mt19937_64 random(options.seed);
  std::vector<double> z(static_cast<std::size_t>(n), 0.0);
  for (std::int64_t k = k_min; k <= k_max; ++k) {
    const double u = static_cast<double>(random() >> 11) * 0x1.0p-53;  // [0, 1), 53 bits
    const double phase = 2.0 * kPi * u;
    // a_k ∝ √G(n_k) = (k/L)^(−w/2) up to the common factor that the MPD scaling replaces.
    const double amplitude = std::pow(static_cast<double>(k), -0.5 * options.psd_exponent);
    const double a_cos = amplitude * std::cos(phase), a_sin = amplitude * std::sin(phase);
    std::int64_t m = 0;  // k·j mod n
    for (std::size_t j = 0; j < z.size(); ++j) {
      const auto mj = static_cast<std::size_t>(m);
      z[j] += a_cos * cos_table[mj] - a_sin * sin_table[mj];  // a cos(θ + φ)
      m += k;
      if (m >= n) m -= n;
    }
  }
  double mean = 0;
  for (double v : z) mean += v;
  mean /= static_cast<double>(n);
  for (double& v : z) v -= mean;
  const double scale = options.mpd_m / MeanProfileDepth_m(z, options.spacing_m);
  for (double& v : z) v *= scale;
  return z;
}

Surface GeneratedSurface(const GeneratedTextureOptions& options) {
  std::vector<double> z = GenerateProfile_m(options);
  std::vector<double> x(z.size());
  for (std::size_t i = 0; i < x.size(); ++i) x[i] = static_cast<double>(i) * options.spacing_m;
  Surface s = Surface::FromProfile(std::move(x), std::move(z));
  s.SetSource(fmt::format("generated (seed {})", options.seed));
  return s;
}

Surface ReadTextureFile(const std::filesystem::path& file) {
  const Reader reader{file};
  const std::vector<Line> lines = ReadLines(file);
  const std::string accepted =
      "x_m,z_m | x_mm,z_mm | grid_z_m,dx_m=<dx>,dy_m=<dy> | grid_z_mm,dx_mm=<dx>,dy_mm=<dy>";
  if (lines.empty())
    reader.Fail(0, "header", "", "empty file: no header line", "a header line: " + accepted);
  const auto header = SplitFields(lines[0].text);
  if (header.size() == 2 && header[0] == "x_m" && header[1] == "z_m")
    return reader.Profile(lines, header, 1.0);
  if (header.size() == 2 && header[0] == "x_mm" && header[1] == "z_mm")
    return reader.Profile(lines, header, 1e-3);
  if (header[0] == "grid_z_m" || header[0] == "grid_z_mm") return reader.Grid(lines, header);
  reader.Fail(lines[0].number, "header", "\"" + lines[0].text + "\"", "unknown header", accepted);
}

}  // namespace tpn::pavement
