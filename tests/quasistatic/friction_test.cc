#include "quasistatic/friction.h"

#include <gtest/gtest.h>

namespace graspsim {
namespace {

TEST(FrictionEdges, Placeholder) { EXPECT_EQ(FrictionEdges(Vec3::UnitZ(), 0.5, 8).cols(), 8); }

}  // namespace
}  // namespace graspsim
