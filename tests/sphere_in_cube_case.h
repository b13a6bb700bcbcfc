#pragma once
// The geometry of validation/cases/sphere_to_cube_face.yaml in long double,
// for the per-entry references (tests/test_certified_entries.cpp,
// bench/sphere_cube_entries.cpp): a ball of radius 0.5 at the centre of a
// cube of side 2, both rotated; the faces in file order, the sphere's frame
// e1 = ref (already ⟂ axis and unit), e2 = axis × e1.
#include "tests/sphere_patch_polygon_reference.h"

namespace vfs::reference::sphere_in_cube {

struct Face {
  LDv o, u, v;
};
inline constexpr long double kRadius = 0.5L;
inline constexpr LDv kCenter = {-0.08L, 3.192L, -2.144L};
inline constexpr LDv kAxis = {0.8L, 0.48L, -0.36L};
inline constexpr LDv kRef = {-0.36L, 0.864L, 0.352L};
inline constexpr Face kFaces[6] = {{{-1, 2, -3}, {-0.72L, 1.728L, 0.704L}, {0.96L, -0.304L, 1.728L}},
                                   {{0.6L, 2.96L, -3.72L}, {0.96L, -0.304L, 1.728L}, {-0.72L, 1.728L, 0.704L}},
                                   {{-1, 2, -3}, {0.96L, -0.304L, 1.728L}, {1.6L, 0.96L, -0.72L}},
                                   {{-1.72L, 3.728L, -2.296L}, {1.6L, 0.96L, -0.72L}, {0.96L, -0.304L, 1.728L}},
                                   {{-1, 2, -3}, {1.6L, 0.96L, -0.72L}, {-0.72L, 1.728L, 0.704L}},
                                   {{-0.04L, 1.696L, -1.272L}, {-0.72L, 1.728L, 0.704L}, {1.6L, 0.96L, -0.72L}}};

}  // namespace vfs::reference::sphere_in_cube
