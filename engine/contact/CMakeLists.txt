# tpn::contact — node-to-surface contact of the tire's outer surface with the rigid pavement:
# penalty-regularised normal law, regularised Coulomb friction with stick/slip history, contact
# resultants and stress fields, the patch outline, the static footprint under load control; the
# verification problems (verification.hpp) that tests and `tpn verify contact` share.
tpn_add_module(NAME contact
  SOURCES
    contact.cpp
    patch.cpp
    footprint.cpp
    rolling.cpp
    verification.cpp
  DEPS tpn::structure tpn::pavement tpn::tire tpn::core tpn::io Eigen3::Eigen TBB::tbb
  PRIVATE_DEPS fmt::fmt)
