#pragma once
// The quick default case's tire structure (data/cases/quick_70kmh.toml: the quick preset's 24 × 21
// shell mesh, 190 kPa), built once per test process and shared by the rolling tests.

#include <filesystem>

#include "core/case.hpp"
#include "structure/tire_structure.hpp"

namespace tpn::testing {

inline const structure::TireStructure& QuickTire() {
  static const structure::TireStructure tire = structure::BuildTireStructure(
      core::LoadCase(std::filesystem::path(TPN_SOURCE_DIR) / "data/cases/quick_70kmh.toml"));
  return tire;
}

}  // namespace tpn::testing
