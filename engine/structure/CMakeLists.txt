# tpn::structure — the linear 4-node shell (MITC4 bending/shear, QM6 membrane, Hughes–Brezzi
# drilling; shell_element.hpp), sections, parallel assembly, the linear static solver, the
# shift-invert Lanczos modal solver (Spectra over Eigen's SimplicialLDLT) and damping; the
# verification problems (verification.hpp) that tests and `tpn verify structure` share.
tpn_add_module(NAME structure
  SOURCES
    benchmark_mesh.cpp
    corotational.cpp
    explicit_dynamics.cpp
    explicit_dynamics_archive.cpp
    damping.cpp
    follower_pressure.cpp
    frequency_response.cpp
    linear_static.cpp
    modal.cpp
    nonlinear_static.cpp
    rigid_tie.cpp
    shell_element.cpp
    shell_model.cpp
    shell_section.cpp
    geometric_stiffness.cpp
    stress_resultants.cpp
    tire_structure.cpp
    verification.cpp
    verification_modal.cpp
  DEPS tpn::core tpn::io tpn::tire Eigen3::Eigen TBB::tbb
  PRIVATE_DEPS fmt::fmt Spectra::Spectra)
