# tpn::pavement — the rigid pavement: surfaces z = h(x, y) (smooth, grooved, textured from a profile
# file or a generated spectrum), their mean profile depth (ISO 13473-1), and the pavement's motion
# in the axle frame (straight, or about a turning centre; slip angle).
tpn_add_module(NAME pavement
  SOURCES
    surface.cpp
    texture.cpp
    motion.cpp
  DEPS tpn::core Eigen3::Eigen
  PRIVATE_DEPS fmt::fmt)
