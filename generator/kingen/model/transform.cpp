#include "kingen/model/transform.hpp"

#include "kingen/diagnostics.hpp"

#include <cctype>

namespace kingen::model {
namespace {

Vec3 unit(int axis) {
    Vec3 v{0, 0, 0};
    v[axis] = 1;
    return v;
}

bool blank(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }

struct Argument {
    std::string text;
    Location where;
};

// One factor: a name and its comma-separated arguments, split at top-level commas.
struct Factor {
    std::string name;
    Location where;
    std::vector<Argument> arguments;
};

std::vector<Factor> split_factors(const spec::Text& text) {
    const std::string& s = text.value;
    std::vector<Factor> factors;
    std::size_t i = 0;
    const auto at = [&](std::size_t offset) { return text.at(offset); };
    while (true) {
        while (i < s.size() && (blank(s[i]) || s[i] == '*')) ++i;
        if (i == s.size()) break;
        Factor f;
        f.where = at(i);
        while (i < s.size() && (std::isalnum(static_cast<unsigned char>(s[i])) || s[i] == '_')) f.name += s[i++];
        if (f.name.empty()) throw Error(at(i), Diagnostic::expected_transform_name, s[i]);
        while (i < s.size() && blank(s[i])) ++i;
        if (i == s.size() || s[i] != '(') throw Error(at(i), Diagnostic::expected_parenthesis, f.name);
        std::size_t start = ++i;
        int depth = 0;
        for (; i < s.size(); ++i) {
            const char c = s[i];
            if (c == '(') ++depth;
            else if ((c == ',' || c == ')') && depth == 0) {
                f.arguments.push_back({s.substr(start, i - start), at(start)});
                start = i + 1;
                if (c == ')') break;
            } else if (c == ')') --depth;
        }
        if (i == s.size()) throw Error(f.where, Diagnostic::missing_parenthesis, f.name);
        ++i;
        factors.push_back(std::move(f));
    }
    return factors;
}

}  // namespace

Motion rotation(int axis, const GiNaC::ex& angle, const Location& where) {
    return {Motion::Kind::rotation, unit(axis), angle, where};
}

Motion translation(int axis, const GiNaC::ex& distance, const Location& where) {
    return {Motion::Kind::translation, unit(axis), distance, where};
}

std::vector<Motion> dh(const GiNaC::ex& theta, const GiNaC::ex& d, const GiNaC::ex& a, const GiNaC::ex& alpha,
                       const Location& where) {
    return {rotation(2, theta, where), translation(2, d, where), translation(0, a, where), rotation(0, alpha, where)};
}

std::vector<Motion> mdh(const GiNaC::ex& alpha, const GiNaC::ex& a, const GiNaC::ex& theta, const GiNaC::ex& d,
                        const Location& where) {
    return {rotation(0, alpha, where), translation(0, a, where), rotation(2, theta, where), translation(2, d, where)};
}

// Number of arguments of each elementary transform; 0 for an unknown name.
static std::size_t arity(const std::string& n) {
    if (n.size() == 2 && (n[0] == 'R' || n[0] == 'T') && n[1] >= 'x' && n[1] <= 'z') return 1;
    if (n == "T" || n == "RPY") return 3;
    if (n == "Rot" || n == "Tu" || n == "DH" || n == "MDH") return 4;
    return 0;
}

std::vector<Motion> parse_transform(const spec::Text& text, const ExpressionParser& expressions) {
    std::vector<Motion> motions;
    const auto append = [&](const std::vector<Motion>& ms) { motions.insert(motions.end(), ms.begin(), ms.end()); };
    for (const Factor& f : split_factors(text)) {
        const std::string& n = f.name;
        const std::size_t expected = arity(n);
        if (expected == 0)
            throw Error(f.where, Diagnostic::unknown_transform, n, "Rx, Ry, Rz, Tx, Ty, Tz, T, Rot, Tu, RPY, DH or MDH");
        if (f.arguments.size() != expected)
            throw Error(f.where, Diagnostic::wrong_arity, n, expected, expected == 1 ? "" : "s", f.arguments.size());
        std::vector<GiNaC::ex> x;
        for (const Argument& a : f.arguments) x.push_back(expressions.parse(a.text, a.where));

        if (expected == 1) {
            const int axis = n[1] - 'x';
            motions.push_back(n[0] == 'R' ? rotation(axis, x[0], f.where) : translation(axis, x[0], f.where));
        } else if (n == "T") {
            for (int k = 0; k < 3; ++k) motions.push_back(translation(k, x[k], f.where));
        } else if (n == "RPY") {  // URDF meaning: Rz(yaw) Ry(pitch) Rx(roll)
            append({rotation(2, x[2], f.where), rotation(1, x[1], f.where), rotation(0, x[0], f.where)});
        } else if (n == "DH") {
            append(dh(x[0], x[1], x[2], x[3], f.where));
        } else if (n == "MDH") {
            append(mdh(x[0], x[1], x[2], x[3], f.where));
        } else {  // Rot(ax, ay, az, angle) and Tu(ax, ay, az, distance): about or along the axis, normalised exactly
            const GiNaC::ex norm2 = (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).expand();
            if (expressions.at_defaults(norm2).is_zero()) throw Error(f.where, Diagnostic::zero_axis, n);
            const GiNaC::ex scale = norm2.is_equal(1) ? GiNaC::ex(1) : 1 / GiNaC::sqrt(norm2);
            motions.push_back({n == "Rot" ? Motion::Kind::rotation : Motion::Kind::translation,
                               {x[0] * scale, x[1] * scale, x[2] * scale}, x[3], f.where});
        }
    }
    return motions;
}

}  // namespace kingen::model
