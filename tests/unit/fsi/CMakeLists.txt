# Unit tests of tpn::fsi: the tire body for the air, the air domain and its adaptation.
tpn_add_gtest(NAME unit_fsi
  SOURCES
    tire_body_test.cpp
    air_domain_test.cpp
    air_run_test.cpp
    coupling_test.cpp
    rolling_surface_test.cpp
    coupled_run_test.cpp
  DEPS tpn::fsi tpn::acoustics tpn::contact tpn::fluid tpn::remesh tpn::structure tpn::tire tpn::core
  LABELS unit parallel)
