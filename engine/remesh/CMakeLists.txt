# tpn::remesh — adaptation of the air's tensor-product Cartesian grid: the criterion of Eq 4.21–4.22,
# per-axis spacings, the secant search of Eq 4.25 for a target cell count, and the conservative
# transfer of cell averages from one grid to another.
tpn_add_module(NAME remesh
  SOURCES
    criterion.cpp
    detail.cpp
    indicator.cpp
    search.cpp
    transfer.cpp
  DEPS tpn::core Eigen3::Eigen TBB::tbb
  PRIVATE_DEPS fmt::fmt)
