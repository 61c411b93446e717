// Closed forms of poses within the print bound, and the product form for the rest.
#include "kingen/emit/printed_poses.hpp"

#include "kingen/derive/closed_form.hpp"
#include "kingen/emit/xml_text.hpp"

namespace kingen::emit {
namespace {

// A name as a LaTeX subscript or superscript: \mathrm{tool\_0}.
std::string tex_name(std::string s) {
    for (std::size_t i = 0; (i = s.find('_', i)) != std::string::npos; i += 2) s.replace(i, 1, "\\_");
    return "\\mathrm{" + s + "}";
}

bool is_ancestor(const model::Model& m, int ancestor, int frame) {
    for (int f = frame; f >= 0; f = m.frames[f].parent)
        if (f == ancestor) return true;
    return false;
}

}  // namespace

std::string written(const Title& t, Format format) {
    switch (format) {
        case Format::latex: return t.symbol + "_{" + tex_name(t.lower) + "}^{" + tex_name(t.upper) + "}";
        case Format::mathml:
            return "<msubsup><mi>" + xml_text(t.symbol) + "</mi><mtext>" + xml_text(t.lower) + "</mtext><mtext>" +
                   xml_text(t.upper) + "</mtext></msubsup>";
        case Format::text: break;
    }
    return t.symbol + "_" + t.lower + "^" + t.upper;
}

std::string product_reason() {
    return "its closed form exceeds " + std::to_string(derive::print_size_bound) + " expression nodes";
}

std::vector<PrintedPose> printed_poses(const model::Model& m, int from, const std::vector<int>& frames, bool points) {
    derive::BoundedClosedForms from_world(m, derive::print_size_bound);
    std::vector<bool> too_large(m.frames.size(), false);
    const auto closed_form = [&](int f) -> std::optional<GiNaC::matrix> {
        if (from == 0) return from_world.pose(f);
        // Nearer to G a pose gets smaller again, so only a frame off G's path inherits its parent's verdict.
        const int parent = m.frames[f].parent;
        if (parent >= 0 && too_large[parent] && !is_ancestor(m, f, from)) return std::nullopt;
        return derive::bounded_closed_form_pose(m, from, f, derive::print_size_bound);
    };
    const auto H = [&](int a, int b) { return Title{"H", m.frames[a].name, m.frames[b].name}; };
    std::vector<PrintedPose> out;
    for (int f : frames) {
        if (std::optional<GiNaC::matrix> pose = closed_form(f)) {
            out.push_back({H(from, f), *pose, std::nullopt});
            continue;
        }
        too_large[f] = true;
        if (const int parent = m.frames[f].parent; parent >= 0) {
            out.push_back({H(parent, f), derive::closed_form_pose(m, parent, f), std::array<Title, 3>{H(from, f), H(from, parent), H(parent, f)}});
        } else {  // H_G^world, through G's parent
            const int via = m.frames[from].parent;
            out.push_back({H(from, via), derive::closed_form_pose(m, from, via), std::array<Title, 3>{H(from, f), H(from, via), H(via, f)}});
        }
    }
    if (points && from == 0)
        for (int p = 0; p < static_cast<int>(m.points.size()); ++p) {
            const model::Point& point = m.points[p];
            const Title name{"p", "world", point.name};
            if (std::optional<GiNaC::matrix> position = from_world.position(p)) {
                out.push_back({name, *position, std::nullopt});
                continue;
            }
            const Title local{"p", m.frames[point.frame].name, point.name};
            out.push_back({local, GiNaC::matrix(3, 1, GiNaC::lst{point.at[0], point.at[1], point.at[2]}),
                           std::array<Title, 3>{name, H(0, point.frame), local}});
        }
    return out;
}

}  // namespace kingen::emit
