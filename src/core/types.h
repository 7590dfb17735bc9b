// Eigen aliases used across the project: double precision for the solver
// (docs/design.md#precision).
#pragma once
#include <Eigen/Dense>
#include <cstdint>

namespace gsph {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Index = std::uint32_t;  // particle index; 32 bits keep neighbour lists compact

}  // namespace gsph
