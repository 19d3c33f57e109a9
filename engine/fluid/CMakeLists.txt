# tpn::fluid — slightly compressible LES of the air around the tire (Eq 4.8–4.13): a stretched
# Cartesian grid, eighth-order central differences with an eighth-order filter, low-storage
# Runge–Kutta, moving no-slip pavement wall, sponge exterior, ghost-cell immersed boundary.
tpn_add_module(NAME fluid
  SOURCES
    grid.cpp
    immersed.cpp
    les.cpp
    solver.cpp
    solver_archive.cpp
    verification.cpp
    verification_radiation.cpp
  DEPS tpn::core tpn::io Eigen3::Eigen TBB::tbb
  PRIVATE_DEPS fmt::fmt)
