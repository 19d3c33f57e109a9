# The air solver against analytic acoustics and flows (quick versions; `tpn verify acoustics
# --preset standard` runs the finer ones).
tpn_add_gtest(NAME verification_fluid
  SOURCES
    acoustic_pulse_test.cpp
    taylor_green_test.cpp
    radiation_test.cpp
    pulsating_sphere_test.cpp
  DEPS tpn::fluid tpn::core fmt::fmt
  LABELS verification)
