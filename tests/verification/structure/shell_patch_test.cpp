// Patch tests on MacNeal & Harder's (1985, Fig. 2) irregular five-element patch
// (structure::PatchTestError, verification.hpp: the patch, the exact membrane and bending fields
// and the rotated placement). The interior nodes must reproduce the field imposed on the four
// boundary nodes to 1e-8 relative, in the xy plane and with the patch rotated and shifted in
// space, and for the combined state on an unsymmetric laminate (B ≠ 0), where constant strain and
// curvature couple.
#include <gtest/gtest.h>

#include <string>

#include "structure/verification.hpp"

namespace tpn::structure {
namespace {

TEST(ShellPatch, ConstantMembraneStrainIsExactOnTheIrregularPatch) {
  EXPECT_LT(PatchTestError(PatchState::kMembrane, false), 1e-8);
  EXPECT_LT(PatchTestError(PatchState::kMembrane, true), 1e-8);
}

TEST(ShellPatch, ConstantCurvatureIsExactOnTheIrregularPatch) {
  EXPECT_LT(PatchTestError(PatchState::kBending, false), 1e-8);
  EXPECT_LT(PatchTestError(PatchState::kBending, true), 1e-8);
}

TEST(ShellPatch, CoupledLaminateStateIsExactOnTheIrregularPatch) {
  std::string why;
  ASSERT_TRUE(PatchTestSection(PatchState::kMembraneAndBending).IsValid(&why)) << why;
  EXPECT_LT(PatchTestError(PatchState::kMembraneAndBending, true), 1e-8);
  EXPECT_LT(PatchTestError(PatchState::kMembraneAndBending, false), 1e-8);
}

}  // namespace
}  // namespace tpn::structure
