// A small, dependency-free SVG writer for one-third-octave bar charts (spectra in the run report
// and in studies) and for line plots on a logarithmic frequency axis (frequency-response
// functions, `tpn frf`) or a linear one (force histories in the run report). The output is a
// standalone SVG that opens in any browser.
#pragma once

#include <string>
#include <vector>

namespace tpn::io {

// One set of bars, one value per band.
struct BarSeries {
  std::string name;               // legend text ("CPX rear, simulated")
  std::vector<double> values_dB;  // one per band; a non-finite value draws no bar
  std::string color;              // any SVG colour ("#1f77b4"); empty picks from a fixed palette
};

// Bands shaded over the whole plot height behind their bars, with a legend entry after the series:
// e.g. the bands that hold an element-passing tone of the tire mesh, a numerical artefact
// (DESIGN.md §5 (e)) that a reader must be able to tell from tire noise at a glance.
struct BandMark {
  std::string name;           // legend text ("element-passing tone of the mesh (artefact)")
  std::vector<size_t> bands;  // indices into band_labels; out-of-range indices are ignored
  // Optional, one per entry of bands: a short tag written above the plot over the column ("×2").
  std::vector<std::string> tags;
  std::string color = "#fbd5a5";  // fill of the shaded columns, light so the bars stay readable
};

struct BandChart {
  std::string title;
  std::string y_label;                   // "Level (dB(A))"
  std::vector<std::string> band_labels;  // x axis, one per band ("100", "125", ... "5000")
  std::vector<BarSeries> series;         // grouped side by side within each band
  std::string footnote;                  // small print under the chart; '\n' starts a new line
  std::string x_label = "One-third-octave band (Hz)";
  std::vector<BandMark> marks;  // drawn behind the bars, listed in the legend after the series
};

// The chart as SVG text: bars grouped per band, band labels rotated 45°, a y axis with 10 dB ticks
// and gridlines over a range chosen from the data (multiples of 10 dB, at least 1 dB below the
// lowest bar so that every bar shows), a legend on the right, the title above and the footnote
// below. Values beyond band_labels.size() are ignored. All text is XML-escaped; numbers are
// printed with fixed precision, so equal charts give byte-identical files. Elements: one <rect>
// for the background and one per drawn bar (with a <title> tooltip); everything else is <path>,
// <line> or <text>. Each mark is one <path class="band-mark"> (one subpath per marked band, with
// a <title> naming the mark) under the bars, and a legend swatch.
std::string BandChartSvg(const BandChart& chart);

// One curve of a line chart: points (x[k], y[k]); a point with non-finite x or y, or x ≤ 0 on a
// logarithmic axis, is a gap that breaks the line. Extra values of the longer of x, y are ignored.
struct LineSeries {
  std::string name;       // legend text ("point mobility, crown")
  std::vector<double> x;  // > 0 on the log axis
  std::vector<double> y;  // in the unit of the chart's y_label (dB, N, …); > 0 on a log_y chart
  std::string color;      // any SVG colour; empty picks from the bar charts' palette
};

enum class AxisScale { kLogarithmic, kLinear };

struct LineChart {
  std::string title;
  std::string x_label = "Frequency (Hz)";
  std::string y_label;  // "Mobility (dB re 1 m/(s·N))"
  std::vector<LineSeries> series;
  std::string footnote;  // small print under the chart; '\n' starts a new line
  AxisScale x_scale = AxisScale::kLogarithmic;
  // The smallest y tick step. 1 suits levels in dB (whole-decibel labels); a quantity whose
  // variation may be a fraction of its unit (a lateral force of a few tenths of a newton) needs a
  // smaller one, and its labels then get the decimals the step needs.
  double min_y_step = 1.0;
  // A logarithmic y axis too (log–log: errors against resolution); points with y ≤ 0 are gaps.
  bool log_y = false;
  bool markers = false;  // a dot at every drawn point (sparse data: convergence studies)
};

// The chart as SVG text. The x axis spans the drawn points' x range exactly: logarithmic, with
// labelled ticks and gridlines at 1, 2 and 5 × 10ᵏ (decades drawn darker), or linear, with ticks
// at the multiples of the smallest 1-2-5 step that gives at most 10 intervals. The y axis is
// linear over a range rounded outward to a tick step of 1, 2 or 5 × 10ᵏ, at least min_y_step
// (the smallest that gives at most 10 intervals); with log_y it spans the drawn points' y rounded
// outward to whole decades, ticks at 1 × 10ᵏ (and 2, 5 × 10ᵏ when it spans at most two decades).
// One <path> polyline per series (and a dot per point with markers), a legend on the right, the
// title above, the axis labels and the footnote below. All text is XML-escaped; numbers have
// fixed precision, so equal charts give byte-identical files. With no drawable point the axes
// are 10…1000 and 0…10. A single x gets half a decade (log) or half a unit (linear) either side.
// Throws std::invalid_argument (a programming error) if min_y_step is not positive and finite.
std::string LineChartSvg(const LineChart& chart);

}  // namespace tpn::io
