// Internal helpers of tpn::remesh shared by its sources; not part of the public API.
#pragma once

#include <array>
#include <cstddef>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "remesh/criterion.hpp"

namespace tpn::remesh::detail {

// Throws core::InputError naming `key` unless given == expected (values per cell).
void CheckSize(std::string_view key, std::size_t given, std::size_t expected);

// Σ values, bit-identical for any thread count: partial sums over fixed chunks of 16384 values
// (parallel), then the partials added in chunk order.
double DeterministicSum(std::span<const double> values);

// Faces of one axis from the old faces and the per-slab targets (AdaptAxes steps 2–4).
using AxisFacesFn = std::function<std::vector<double>(
    std::span<const double> old_faces, const std::vector<double>& target,
    const AxisRefinementOptions& options, int axis)>;

// The search of SearchCellCount once the inputs are checked: slab_max[a][s] is the largest
// indicator of old slab s along axis a, mean_indicator the mean over all cells (search.cpp).
CellCountSearchResult RunSecant(const std::array<std::vector<double>, 3>& slab_max,
                                double mean_indicator, const TensorGrid& old_grid,
                                const CellCountSearchOptions& options,
                                const AxisRefinementOptions& refinement,
                                const AxisFacesFn& axis_faces);

}  // namespace tpn::remesh::detail
