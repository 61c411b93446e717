// The IK derivations (kingen/ik/derivation.hpp) step by step against the runtime's atan2 toolbox (rt/atan2_solvers):
// at random configurations, each step's coefficients evaluated at H = FK(q) (the runtime's) and the true values of
// the joints solved before it give an equation whose solutions, by the runtime's solver, contain the step's joint.
#include "symbolic_support.hpp"

#include "kingen/ik/derivation.hpp"
#include "kingen/model/to_runtime.hpp"

#include <kingen/rt/atan2_solvers.hpp>
#include <kingen/rt/forward_kinematics.hpp>

#include <catch2/catch.hpp>

#include <cmath>
#include <random>

using namespace kingen;

namespace {

double number(const GiNaC::ex& e, const GiNaC::exmap& at) {
    const GiNaC::ex v = GiNaC::evalf(e.subs(at));
    REQUIRE(GiNaC::is_a<GiNaC::numeric>(v));
    return GiNaC::ex_to<GiNaC::numeric>(v).to_double();
}

// The distance of angle a from b modulo 2 pi.
double angle_distance(double a, double b) { return std::abs(std::remainder(a - b, 2 * M_PI)); }

bool contains(const rt::AngleSolutions& solutions, double angle) {
    for (double s : solutions)
        if (angle_distance(s, angle) <= 1e-7) return true;
    return false;
}

struct Arm {
    const char* spec;  // a path under the repository
    const char* frame;
    std::vector<std::string> free;
};

constexpr int configurations = 10;

// Returns how many steps were the slides' pair form, checked by rt::solve_cos_sin_pair too.
int check_steps(const Arm& arm) {
    const model::Model m = model::load(std::string(KINGEN_SOURCE_DIR) + "/" + arm.spec);
    const int frame = m.frame_index(arm.frame);
    std::vector<int> free;
    for (const std::string& name : arm.free)
        for (int j = 0; j < m.dof(); ++j)
            if (m.joints[j].name == name) free.push_back(j);
    const ik::Derivation d = ik::derive_ik(m, frame, free, {});
    const rt::Model runtime = model::to_runtime(m, model::parameter_values(m));
    const GiNaC::exmap parameters = m.parameter_values();
    std::mt19937 engine(29);
    std::uniform_real_distribution<double> uniform(-2.5, 2.5);
    int checked = 0, pairs = 0;
    for (int n = 0; n < configurations; ++n) {
        Eigen::VectorXd q(m.dof());
        for (int j = 0; j < m.dof(); ++j) q[j] = m.joints[j].type == model::Joint::Type::prismatic ? 0.2 + 0.1 * uniform(engine) : uniform(engine);
        const Eigen::Matrix4d H = rt::pose(runtime, q, frame);
        GiNaC::exmap at = parameters;
        for (int j = 0; j < m.dof(); ++j) at[m.joints[j].symbol] = q[j];
        for (int i = 0; i < 12; ++i) at[d.chain.target[i]] = H(i / 4, i % 4);
        for (const ik::CirclePair& p : d.chain.constants) {
            at[p.c] = number(GiNaC::cos(p.angle), at);
            at[p.s] = number(GiNaC::sin(p.angle), at);
        }
        for (const ik::Step& s : d.steps) {
            const ik::Unknown& u = d.chain.unknowns[s.unknown];
            const double amount = number(u.offset + u.scale * m.joints[u.joint].symbol, at);  // the motion's angle or length
            INFO(arm.spec << " at q = " << q.transpose() << ", step " << m.joints[u.joint].name << ": " << ik::describe(s.pattern));
            const ik::Coefficients& e = s.equations.front();
            const double a = number(e.a, at), b = number(e.b, at), dd = number(e.d, at);
            switch (s.pattern) {
            case ik::Pattern::cos_sin: CHECK(contains(rt::solve_cos_sin(a, b, dd, 1e-9), amount)); break;
            case ik::Pattern::cos_sin_pair:
                for (const ik::Coefficients& row : s.equations)
                    CHECK(std::abs(number(row.a, at) * std::cos(amount) + number(row.b, at) * std::sin(amount) - number(row.d, at)) <= 1e-9);
                // The slides' pair A cos - B sin = c, A sin + B cos = d: rows (A, -B | c) and (B, A | d).
                if (s.equations.size() == 2 && std::abs(number(s.equations[1].a, at) + b) <= 1e-12 &&
                    std::abs(number(s.equations[1].b, at) - a) <= 1e-12) {
                    CHECK(contains(rt::solve_cos_sin_pair(a, -b, dd, number(s.equations[1].d, at)), amount));
                    ++pairs;
                }
                break;
            case ik::Pattern::cos_and_sin_squared:
                CHECK(contains(rt::solve_cos(dd / a, 1e-9), amount));
                CHECK(std::abs(number(s.y, at) - std::pow(std::sin(amount), 2)) <= 1e-9);
                break;
            case ik::Pattern::sin_and_cos_squared:
                CHECK(contains(rt::solve_sin(dd / b, 1e-9), amount));
                CHECK(std::abs(number(s.y, at) - std::pow(std::cos(amount), 2)) <= 1e-9);
                break;
            case ik::Pattern::linear: CHECK(std::abs(dd / a - amount) <= 1e-9); break;
            case ik::Pattern::linear_group: {
                double A = 0, P = 0;
                for (const ik::Coefficients& row : s.equations) {
                    const double ai = number(row.a, at), di = number(row.d, at);
                    CHECK(std::abs(ai * amount - di) <= 1e-9);
                    A += ai * ai;
                    P += ai * di;
                }
                CHECK(std::abs(P / A - amount) <= 1e-9);
                break;
            }
            case ik::Pattern::quadratic: CHECK(std::abs(a * amount * amount + b * amount - dd) <= 1e-9); break;
            }
            if (u.prismatic) at[u.d] = amount;
            else {
                at[u.c] = std::cos(amount);
                at[u.s] = std::sin(amount);
            }
            ++checked;
        }
    }
    CHECK(checked == configurations * static_cast<int>(d.steps.size()));
    return pairs;
}

}  // namespace

TEST_CASE("IK derivations step by step: the runtime's atan2 solvers find each joint from its step's equation", "[ik][ik-steps]") {
    const std::vector<Arm> arms = {
        {"specs/ur5.yaml", "tool0", {}},
        {"specs/two_link_arm.yaml", "tip", {}},
        {"specs/scara.yaml", "tool", {}},
        {"specs/tower_crane.yaml", "load", {}},
        {"specs/panda.yaml", "flange", {"joint7"}},
        {"tests/ik/specs/puma560.yaml", "tool0", {}},
        {"tests/ik/specs/stanford_arm.yaml", "tool0", {}},
        {"tests/ik/specs/iiwa14.yaml", "flange", {"q3"}},
    };
    int pairs = 0;
    for (const Arm& arm : arms) pairs += check_steps(arm);
    CHECK(pairs > 0);
}

TEST_CASE("IK of a chain with no decoupling structure is refused, naming what was solved and what was left", "[ik]") {
    const model::Model m = model::load(std::string(KINGEN_SOURCE_DIR) + "/tests/bad_specs/ik/unsolvable.yaml");
    try {
        ik::derive_ik(m, m.frame_index("f"), {}, {"spec.yaml", 22, 11});
        FAIL("derived");
    } catch (const Error& e) {
        CHECK_THAT(e.message(), Catch::Contains("(no consecutive axes are parallel or meet)") &&
                                    Catch::Contains("after solving none") && Catch::Contains("q1, q2, q3, q4, q5, q6 alone") &&
                                    Catch::Contains("numeric IK"));
    }
}
