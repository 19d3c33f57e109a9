# Verification: each test compares against an analytic answer. One executable; append sources.
tpn_add_gtest(NAME verification_acoustics
  SOURCES
    acoustics_parseval_test.cpp
    acoustics_run_record_test.cpp
    acoustics_tone_test.cpp
    acoustics_tone_separation_test.cpp
    acoustics_white_noise_test.cpp
  DEPS tpn::acoustics tpn::io tpn::core Eigen3::Eigen fmt::fmt
  LABELS verification)
# Explicit dynamics of the whole quick tire: rigid spin (angular momentum), prescribed hub.
tpn_add_gtest(NAME verification_explicit
  SOURCES
    explicit_rolling_test.cpp
  DEPS tpn::structure tpn::core
  LABELS verification)
add_subdirectory(structure)
# The rolling quick tire: energy balance, free rolling, slip and slip-angle force signs.
tpn_add_gtest(NAME verification_rolling
  SOURCES
    rolling_test.cpp
  DEPS tpn::contact tpn::structure tpn::pavement tpn::core fmt::fmt TBB::tbb
  LABELS verification)
add_subdirectory(fluid)
# The partitioned coupling (Eq 4.14–4.20) on the piston closing an anechoic tube of air.
tpn_add_gtest(NAME verification_coupling
  SOURCES
    coupling_test.cpp
  DEPS tpn::fsi tpn::core
  LABELS verification)

# The stiffness calibration recovers the constants that footprints determine (quick mesh, ≈ 1 min);
# the friction calibration meets a level the model made at a known μ (quick, ≈ 100 s).
tpn_add_gtest(NAME verification_calibrate
  SOURCES
    calibrate_identifiability_test.cpp
    calibrate_friction_test.cpp
  DEPS tpn::calibrate tpn::core fmt::fmt
  LABELS verification)
