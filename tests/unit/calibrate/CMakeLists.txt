# Unit tests of tpn::calibrate: the footprint file, the parameters and their admissibility, the
# genetic search and refinements on a small footprint problem (quick mesh, ≈ 2 min), the
# effective-friction search on analytic levels.
tpn_add_gtest(NAME unit_calibrate
  SOURCES
    measured_footprints_test.cpp
    stiffness_parameters_test.cpp
    methods_test.cpp
    friction_search_test.cpp
  DEPS tpn::calibrate tpn::tire tpn::core fmt::fmt TBB::tbb
  LABELS unit parallel)
