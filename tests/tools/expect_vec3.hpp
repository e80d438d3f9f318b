// A GoogleTest check of a double-precision vector, component by component.
#pragma once

#include <gtest/gtest.h>

#include "tools/polygon_mesh.hpp"

namespace testvec {

inline void expect_near(const tools::Vec3& got, const tools::Vec3& want, double tol = 1e-12) {
  EXPECT_NEAR(got.x, want.x, tol);
  EXPECT_NEAR(got.y, want.y, tol);
  EXPECT_NEAR(got.z, want.z, tol);
}

}  // namespace testvec
