// Tests of model.hpp's member functions: affine amounts, name lookup and validation.
#include "kingen/rt/model.hpp"

#include "test_models.hpp"
#include "test_support.hpp"

#include <stdexcept>

using namespace kingen::rt;
using Catch::Matchers::Contains;
using kingen::rt::test::TwoLinkArm;

TEST_CASE("Affine evaluates constant + sum of coefficient * q[joint]", "[model]") {
    const Eigen::Vector3d q(0.5, -2.0, 7.0);
    CHECK(Affine{}(q) == 0.0);
    CHECK(Affine{1.5, {}}(q) == 1.5);
    CHECK(Affine{1.5, {{0, 2.0}, {2, -0.25}}}(q) == 1.5 + 2.0 * 0.5 - 0.25 * 7.0);
    // A joint may appear twice; its terms add.
    CHECK(Affine{0.0, {{1, 1.0}, {1, 3.0}}}(q) == -8.0);
}

TEST_CASE("Affine::rate is sum of coefficient * qdot[joint]: the constant drops out", "[model]") {
    const Eigen::Vector3d qdot(0.5, -2.0, 7.0);
    CHECK(Affine{1.5, {}}.rate(qdot) == 0.0);
    CHECK(Affine{1.5, {{0, 2.0}, {2, -0.25}}}.rate(qdot) == 2.0 * 0.5 - 0.25 * 7.0);
    CHECK(Affine{0.0, {{1, 1.0}, {1, 3.0}}}.rate(qdot) == -8.0);
}

TEST_CASE("frame_index and point_index find names or return -1", "[model]") {
    const Model model = TwoLinkArm{}.model();
    CHECK(model.frame_index("world") == 0);
    CHECK(model.frame_index("ee") == 3);
    CHECK(model.frame_index("c1") == -1);
    CHECK(model.point_index("c2") == 1);
    CHECK(model.point_index("link1") == -1);
}

TEST_CASE("validate accepts a consistent model and names the first inconsistency", "[model]") {
    const Model arm = TwoLinkArm{}.model();
    CHECK_NOTHROW(arm.validate());

    Model model = arm;
    SECTION("no world") {
        model.frames.clear();
        CHECK_THROWS_WITH(model.validate(), Contains("frames[0] must be the root"));
    }
    SECTION("world with a parent") {
        model.frames[0].parent = 1;
        CHECK_THROWS_WITH(model.validate(), Contains("frames[0] must be the root"));
    }
    SECTION("world with motions") {
        model.frames[0].motions = model.frames[1].motions;
        CHECK_THROWS_WITH(model.validate(), Contains("frames[0] must be the root"));
    }
    SECTION("parent after its child") {
        model.frames[2].parent = 3;
        CHECK_THROWS_AS(model.validate(), std::invalid_argument);
        CHECK_THROWS_WITH(model.validate(), Contains("frame 2 ('link2') has parent 3"));
    }
    SECTION("non-unit axis") {
        model.frames[1].motions[0].axis = Eigen::Vector3d(1, 1e-5, 0);  // norm 1 + 5e-11
        CHECK_THROWS_WITH(model.validate(),
                          Contains("frame 1 ('link1'), motion 0: axis is not a unit vector (|norm - 1| = 5e-11)"));
    }
    SECTION("joint index out of range") {
        model.frames[2].motions[1].amount.terms[0].first = 2;
        CHECK_THROWS_WITH(model.validate(), Contains("motion 1: joint index 2 is outside [0, 2)"));
    }
    SECTION("point in a missing frame") {
        model.points[1].frame = 4;
        CHECK_THROWS_WITH(model.validate(), Contains("point 'c2' lies in frame 4"));
    }
}
