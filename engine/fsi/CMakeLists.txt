# tpn::fsi — the tire and the air together: the tire's closed body for the air model, the air
# domain of a case, the air-only run around a prescribed rolling tire (`tpn air`), and the
# partitioned coupling of Eq 4.14–4.20 with its piston–air verification.
tpn_add_module(NAME fsi
  SOURCES
    tire_body.cpp
    air_domain.cpp
    air_model.cpp
    air_run.cpp
    rolling_surface.cpp
    coupled_run.cpp
    checkpoint.cpp
    coupling.cpp
    verification_piston.cpp
  DEPS tpn::graph tpn::fluid tpn::remesh tpn::acoustics tpn::contact tpn::structure tpn::pavement tpn::tire
       tpn::io tpn::core Eigen3::Eigen TBB::tbb
  PRIVATE_DEPS fmt::fmt)
