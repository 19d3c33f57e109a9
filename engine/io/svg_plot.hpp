// A small, dependency-free SVG writer for one-third-octave bar charts (spectra in the run report
// and in studies) and for line plots on a logarithmic frequency axis (frequency-response
// functions, `tpn frf`). The output is a standalone SVG that opens in any browser.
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

struct BandChart {
  std::string title;
  std::string y_label;                   // "Level (dB(A))"
  std::vector<std::string> band_labels;  // x axis, one per band ("100", "125", ... "5000")
  std::vector<BarSeries> series;         // grouped side by side within each band
  std::string footnote;                  // small print under the chart; '\n' starts a new line
  std::string x_label = "One-third-octave band (Hz)";
};

// The chart as SVG text: bars grouped per band, band labels rotated 45°, a y axis with 10 dB ticks
// and gridlines over a range chosen from the data (multiples of 10 dB, at least 1 dB below the
// lowest bar so that every bar shows), a legend on the right, the title above and the footnote
// below. Values beyond band_labels.size() are ignored. All text is XML-escaped; numbers are
// printed with fixed precision, so equal charts give byte-identical files. Elements: one <rect>
// for the background and one per drawn bar (with a <title> tooltip); everything else is <path>,
// <line> or <text>.
std::string BandChartSvg(const BandChart& chart);

// One curve of a line chart: points (x[k], y[k]); a point with non-finite y or x ≤ 0 (or
// non-finite) is a gap that breaks the line. Extra values of the longer of x, y are ignored.
struct LineSeries {
  std::string name;       // legend text ("point mobility, crown")
  std::vector<double> x;  // > 0, on the log axis
  std::vector<double> y;  // dB (or, on a log_y chart, > 0)
  std::string color;      // any SVG colour; empty picks from the bar charts' palette
};

struct LineChart {
  std::string title;
  std::string x_label = "Frequency (Hz)";
  std::string y_label;  // "Mobility (dB re 1 m/(s·N))"
  std::vector<LineSeries> series;
  std::string footnote;  // small print under the chart; '\n' starts a new line
  // A logarithmic y axis too (log–log: errors against resolution); points with y ≤ 0 are gaps.
  bool log_y = false;
  bool markers = false;  // a dot at every drawn point (sparse data: convergence studies)
};

// The chart as SVG text: a logarithmic x axis spanning the drawn points' x range (exactly), with
// labelled ticks and gridlines at 1, 2 and 5 × 10ᵏ (decades drawn darker); a linear y axis in dB
// over a range rounded outward to a tick step of 1, 2, 5, 10, 20 or 50 dB (the smallest that gives
// at most 10 intervals); one <path> polyline per series, a legend on the right, the title above,
// the axis labels and the footnote below. All text is XML-escaped; numbers have fixed precision,
// so equal charts give byte-identical files. With no drawable point the axes are 10…1000 and
// 0…10 dB. With log_y the y axis spans the drawn points' y rounded outward to whole decades,
// ticks at 1 × 10ᵏ (and 2, 5 × 10ᵏ when it spans at most two decades).
std::string LineChartSvg(const LineChart& chart);

}  // namespace tpn::io
