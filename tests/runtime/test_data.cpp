// Tests of data.hpp: a Data holds one pose per frame and one position per point of its model.
#include "kingen/rt/data.hpp"

#include "test_models.hpp"
#include "test_support.hpp"

using namespace kingen::rt;

TEST_CASE("Data is sized from its model and starts at identity poses and zero positions", "[data]") {
    const Model model = test::TwoLinkArm{}.model();
    const Data data(model);
    REQUIRE(data.poses.size() == model.frames.size());
    REQUIRE(data.positions.size() == model.points.size());
    for (const Eigen::Matrix4d& H : data.poses) CHECK(H == Eigen::Matrix4d::Identity());
    for (const Eigen::Vector3d& p : data.positions) CHECK(p == Eigen::Vector3d::Zero());
}
