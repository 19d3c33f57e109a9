// A dependency-free SVG colour map of a scalar field on a 2-D mesh of quadrilaterals and
// triangles: tire footprints (contact stress in kPa over the patch, axes in mm) and, later, sound
// pressure level maps. The output is a standalone SVG that opens in any browser, drawn in the
// style of svg_plot.hpp (same fonts, greys, title and footnote placement).
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

namespace tpn::io {

// Plain data: a mesh in the axis units, one scalar per point or per cell, optional outlines.
struct ScalarMap {
  std::string title;               // "Footprint, 2920 N: vertical contact stress"
  std::string x_label = "x (mm)";  // axis labels; the points are in these units
  std::string y_label = "y (mm)";
  std::string value_label;  // colour bar label, "vertical stress (kPa)"

  std::vector<std::array<double, 2>> points;  // vertex coordinates (x, y), finite
  std::vector<std::array<int, 4>> quads;      // vertex ids into points, either orientation
  std::vector<std::array<int, 3>> triangles;  // vertex ids into points

  // Exactly one of the two is non-empty. A non-finite value draws nothing where it is used.
  std::vector<double> point_values;  // one per point: interpolated over each cell (see below)
  std::vector<double> cell_values;   // one per cell, quads first, then triangles: flat colours

  // Closed polylines drawn in black on top of the map (e.g. the interpolated patch edge); each
  // needs at least 2 finite points, the last one is joined back to the first.
  std::vector<std::vector<std::array<double, 2>>> outlines;

  // Colour range: value_min maps to viridis' first colour, value_max to its last; values outside
  // are clamped. NaN takes the bound from the finite values in use (0…1 if there are none). A
  // range narrower than 1e-9 of its magnitude (e.g. all values equal) is widened upward by 5 % of
  // |min| (by 1 if min = 0).
  double value_min = std::numeric_limits<double>::quiet_NaN();
  double value_max = std::numeric_limits<double>::quiet_NaN();
  // Cells (cell_values) or sub-cells (point_values) whose value is < value_min are left blank;
  // a value equal to value_min is drawn. To blank the zero stress outside a footprint, set
  // value_min a little above zero (e.g. 1 kPa).
  bool hide_below_min = false;

  // point_values only: sub-cells per cell edge. 0 = automatic: each edge direction of a cell is
  // split into round(length / 6 px) pieces, at least 1 and at most 16, so that the sub-cells are
  // about 4–9 px across whatever the mesh, and the file size is bounded by the plot area (at most
  // one sub-cell per 16 px², typically one per 36 px², about 4 000 for a full-width patch) plus one
  // per cell smaller than that. A fixed n ≥ 1 splits every quad into n × n and every triangle
  // into n² sub-cells.
  int subdivisions = 0;

  std::string footnote;  // small print under the map; '\n' starts a new line

  // Prefix of the ids of the SVG's elements (the colour bar's gradient is "<id_prefix>-viridis").
  // Ids are shared by a whole HTML page, so each map inlined in one page (the run report) needs
  // its own prefix. A letter, then letters, digits, '-' or '_'.
  std::string id_prefix = "tpn";
};

// The map as SVG text, 640 px wide.
//
// Geometry: equal aspect ratio (one axis unit is the same number of pixels in x and y). The axes
// span the bounding box of the points and outlines plus 3 % of its larger side at each end; the
// plot is as wide as the canvas allows, its height follows from the aspect ratio and is clamped
// to 160…560 px — a taller domain narrows the plot (centred) instead, a flatter one gets a longer
// y range (centred), so the aspect ratio is never distorted. A single point gets one unit around.
// Both axes share one tick step (1, 2 or 5 × 10ᵏ, the smallest that puts ticks at least 40 px
// apart), with light grey grid lines under the map and a frame around it.
//
// Colours: matplotlib's 256-entry viridis table; value v takes entry floor(256 t), t = (v − min) /
// (max − min) clamped to [0, 1] (so min gives #440154 and max gives #fde725). point_values are
// drawn by splitting each quad into sub-quads on its bilinear (Q4) parameter grid and each
// triangle into sub-triangles on its barycentric grid; each sub-cell is flat-coloured by the
// field interpolated (bilinearly / linearly, as the finite element does) at its centre. A vertical
// colour bar right of the plot shows the range with 1-2-5 ticks and value_label.
//
// Output: the sub-cells and cells are written as one <path> per colour (one "M…Z" subpath per
// polygon) inside <g class="map">, stroked in their own colour (0.5 px) so that neighbours show no
// anti-aliasing seams; outlines are <path>s in <g class="outlines">. Coordinates are written in
// pixels with one decimal and all text is XML-escaped, so equal maps give byte-identical files.
//
// Throws std::invalid_argument (a programming error, not user input) naming the field, index and
// value when: a vertex id is out of range; both or neither of point_values and cell_values are
// given, or their size does not match the points or cells; a point or outline coordinate is not
// finite; an outline has fewer than 2 points; value_min or value_max is infinite, or value_min >
// value_max; subdivisions is outside 0…64; id_prefix is not a letter followed by letters, digits,
// '-' or '_'.
std::string ScalarMapSvg(const ScalarMap& map);

}  // namespace tpn::io
