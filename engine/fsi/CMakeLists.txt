# tpn::fsi — the tire and the air together: the tire's closed body for the air model, the air
# domain of a case, and the air-only run around a prescribed rolling tire (`tpn air`); the
# coupled run builds on these.
tpn_add_module(NAME fsi
  SOURCES
    tire_body.cpp
    air_domain.cpp
    air_run.cpp
  DEPS tpn::fluid tpn::remesh tpn::acoustics tpn::contact tpn::structure tpn::pavement tpn::tire
       tpn::core Eigen3::Eigen TBB::tbb
  PRIVATE_DEPS fmt::fmt)
