# Unit tests of tpn::structure: element invariants, sections, assembly, mass, coupling, options.
tpn_add_gtest(NAME unit_structure
  SOURCES
    assembly_test.cpp
    corotational_test.cpp
    damping_test.cpp
    explicit_dynamics_test.cpp
    frequency_response_test.cpp
    follower_pressure_test.cpp
    modal_test.cpp
    nonlinear_static_test.cpp
    rigid_tie_test.cpp
    shell_element_test.cpp
    shell_section_test.cpp
    geometric_stiffness_test.cpp
    tire_structure_test.cpp
  DEPS tpn::structure tpn::io tpn::tire tpn::core TBB::tbb
  LABELS unit parallel)
