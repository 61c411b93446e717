// Turns a URDF into the spec AST: urdfdom reads the values, a TinyXML pass over the same text gives the
// elements' lines, the order of links and joints, and the texts urdfdom does not keep (rpy).
#include "kingen/urdf/read.hpp"

#include "kingen/diagnostics.hpp"
#include "kingen/urdf/exact_angle.hpp"
#include "kingen/urdf/identifiers.hpp"
#include "kingen/urdf/tree.hpp"
#include "kingen/urdf/urdfdom_model.hpp"

#include <fmt/format.h>
#include <urdf_model/pose.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

namespace kingen::urdf {
namespace {

using ::urdf::Joint;

const char* const world = "world";

bool is_moving(int type) { return type == Joint::REVOLUTE || type == Joint::CONTINUOUS || type == Joint::PRISMATIC; }
bool is_rotation(int type) { return type == Joint::REVOLUTE || type == Joint::CONTINUOUS; }

std::string triple(const std::string& a, const std::string& b, const std::string& c) {
    return a + ", " + b + ", " + c;
}

std::string decimals(const ::urdf::Vector3& v) { return triple(decimal(v.x), decimal(v.y), decimal(v.z)); }

bool is_zero(const ::urdf::Vector3& v) { return v.x == 0 && v.y == 0 && v.z == 0; }

// The identifiers given to one kind of name, each checked against the others.
class Identifiers {
public:
    Identifiers(NameKind kind, const char* what, std::string file) : kind_(kind), what_(what), file_(std::move(file)) {}

    // The identifier of `name`, and its URDF name where that differs; `element` is where it is declared.
    std::pair<std::string, std::optional<spec::Text>> add(const std::string& name, const TiXmlElement& element) {
        const std::string mapped = identifier(name, kind_);
        const Location where = location(file_, element);
        const auto [first, fresh] = taken_.emplace(mapped, std::make_pair(name, where.line));
        if (!fresh)
            throw Error(where, Diagnostic::urdf_name_collision, what_, first->second.first, first->second.second, name,
                        mapped);
        if (mapped == name) return {mapped, std::nullopt};
        return {mapped, spec::Text{name, where, {}}};
    }

private:
    NameKind kind_;
    const char* what_;
    std::string file_;
    std::map<std::string, std::pair<std::string, int>> taken_;  // identifier: URDF name, line
};

class Importer {
public:
    Importer(const std::string& file, const Tree& tree, const ::urdf::ModelInterface& model)
        : file_(file), tree_(tree), model_(model), links_(NameKind::link, "link", file),
          joints_(NameKind::joint, "joint", file) {}

    spec::Spec run(const TiXmlElement& robot, const Selection& selection) {
        select(selection);
        check_joints();
        name_links();
        name_joints();
        spec::Spec spec;
        spec.file = file_;
        const Location at = location(file_, robot);
        const std::string basename = std::filesystem::path(file_).filename().string();
        spec.name = {identifier(model_.getName(), NameKind::robot), at, {}};
        spec.source = spec::Text{basename, at, {}};
        spec.description = model_.getName() + ", imported from " + basename;
        for (int j : joints_in_selection()) add_joint(spec, j);
        add_frames(spec, root_);
        return spec;
    }

private:
    Location at(const TiXmlElement& element) const { return location(file_, element); }
    spec::Text text(std::string value, const TiXmlElement& element) const { return {std::move(value), at(element), {}}; }

    const Joint& joint(int j) const { return *model_.joints_.at(tree_.joints[j].name); }
    bool is_mimic(int j) const { return is_moving(joint(j).type) && joint(j).mimic; }

    int child_joint_of(int link) const { return tree_.links[link].parent_joint; }

    void select(const Selection& selection) {
        root_ = selection.root.empty() ? tree_.root : tree_.link(selection.root);
        if (root_ < 0) throw Error(fmt::format("unknown root link '{}' in {}", selection.root, file_));
        selected_.assign(tree_.links.size(), selection.tips.empty());
        if (selection.tips.empty()) return;
        for (const std::string& tip : selection.tips) {
            int link = tree_.link(tip);
            if (link < 0) throw Error(fmt::format("unknown tip link '{}' in {}", tip, file_));
            std::vector<int> path;
            for (; link >= 0 && link != root_; link = parent_link(link)) path.push_back(link);
            if (link < 0)
                throw Error(fmt::format("tip link '{}' is not below the root link '{}' in {}", tip,
                                        tree_.links[root_].name, file_));
            for (int l : path) selected_[l] = true;
        }
        selected_[root_] = true;
    }

    int parent_link(int link) const {
        const int j = child_joint_of(link);
        return j < 0 ? -1 : tree_.joints[j].parent;
    }

    // Without tips every link is marked; the subtree of the root is what the walk from it reaches.
    bool in_selection(int link) const {
        for (int l = link; l >= 0; l = parent_link(l))
            if (l == root_) return selected_[link];
        return false;
    }

    // The joints between selected links, in document order.
    std::vector<int> joints_in_selection() const {
        std::vector<int> joints;
        for (std::size_t j = 0; j < tree_.joints.size(); ++j) {
            const int child = tree_.joints[j].child;
            if (child != root_ && in_selection(child)) joints.push_back(static_cast<int>(j));
        }
        return joints;
    }

    void check_joints() const {
        for (int j : joints_in_selection()) {
            const TreeJoint& tj = tree_.joints[j];
            const Joint& urdf = joint(j);
            if (urdf.type == Joint::FLOATING || urdf.type == Joint::PLANAR)
                throw Error(at(*tj.element), Diagnostic::urdf_unsupported_joint, tj.name, tj.type);
            if (is_moving(urdf.type) && is_zero(urdf.axis)) {
                const TiXmlElement* axis = tj.element->FirstChildElement("axis");
                throw Error(at(axis ? *axis : *tj.element), Diagnostic::urdf_zero_axis, tj.name);
            }
            if (is_mimic(j)) check_master(j);
        }
    }

    void check_master(int j) const {
        const TreeJoint& tj = tree_.joints[j];
        const std::string& name = joint(j).mimic->joint_name;
        const Location where = at(*tj.element->FirstChildElement("mimic"));
        const int master = tree_.joint(name);
        if (master < 0) throw Error(where, Diagnostic::urdf_mimic_unknown_joint, tj.name, name);
        const char* why = nullptr;
        if (!is_moving(joint(master).type)) why = "not a moving joint";
        else if (is_mimic(master)) why = "a mimic joint itself";
        else if (tree_.joints[master].child == root_ || !in_selection(tree_.joints[master].child))
            why = "outside the selected links";
        if (why) throw Error(where, Diagnostic::urdf_mimic_not_free, tj.name, name, why);
    }

    // In document order, so that a collision names the earlier link first.
    void name_links() {
        for (int l = 0; l < static_cast<int>(tree_.links.size()); ++l) {
            const TreeLink& link = tree_.links[l];
            if (!in_selection(l)) continue;
            if (l == root_ && link.name == world) link_names_[l] = {world, std::nullopt};
            else link_names_[l] = links_.add(link.name, *link.element);
        }
    }

    void name_joints() {
        for (int j : joints_in_selection())
            if (is_moving(joint(j).type)) joint_names_[j] = joints_.add(tree_.joints[j].name, *tree_.joints[j].element);
    }

    void add_joint(spec::Spec& spec, int j) {
        const auto found = joint_names_.find(j);
        if (found == joint_names_.end()) return;  // fixed
        const TiXmlElement& element = *tree_.joints[j].element;
        const Joint& urdf = joint(j);
        const auto& [name, urdf_name] = found->second;
        if (urdf.mimic) {
            const TiXmlElement& mimic = *element.FirstChildElement("mimic");
            spec::Mimic m;
            m.name = text(name, element);
            m.joint = text(joint_names_.at(tree_.joint(urdf.mimic->joint_name)).first, mimic);
            if (mimic.Attribute("multiplier")) m.multiplier = text(decimal(urdf.mimic->multiplier), mimic);
            if (mimic.Attribute("offset")) m.offset = text(value_text(urdf.type, urdf.mimic->offset), mimic);
            m.urdf_name = urdf_name;
            m.where = at(element);
            spec.mimic.push_back(m);
            return;
        }
        spec::Joint out;
        out.name = text(name, element);
        out.type = text(is_rotation(urdf.type) ? "revolute" : "prismatic", element);
        if (const TiXmlElement* limit = element.FirstChildElement("limit")) {
            // lower = upper (urdfdom's 0, 0 for attributes left out) and velocity 0 are how URDF files say
            // nothing (the double pendulum writes both): not limits to honour.
            if (urdf.type != Joint::CONTINUOUS && urdf.limits->lower != urdf.limits->upper) {
                out.lower = text(value_text(urdf.type, urdf.limits->lower), *limit);
                out.upper = text(value_text(urdf.type, urdf.limits->upper), *limit);
            }
            if (limit->Attribute("velocity") && urdf.limits->velocity != 0) out.velocity = text(decimal(urdf.limits->velocity), *limit);
        }
        out.urdf_name = urdf_name;
        out.where = at(element);
        spec.joints.push_back(out);
    }

    // A joint value as text: an angle for rotations, a length for translations.
    static std::string value_text(int type, double value) {
        return is_rotation(type) ? exact_angle(value) : decimal(value);
    }

    void add_frames(spec::Spec& spec, int link) {
        const TreeLink& l = tree_.links[link];
        if (!(link == root_ && l.name == world)) {
            spec::Frame frame;
            const auto& [name, urdf_name] = link_names_.at(link);
            frame.name = text(name, *l.element);
            frame.urdf_name = urdf_name;
            if (link == root_) {
                frame.parent = text(world, *l.element);
                frame.transform = text("", *l.element);
                frame.comment = "root link";
                frame.where = at(*l.element);
            } else {
                const TreeJoint& j = tree_.joints[child_joint_of(link)];
                frame.parent = text(link_names_.at(j.parent).first, *j.element->FirstChildElement("parent"));
                const TiXmlElement* origin = j.element->FirstChildElement("origin");
                frame.transform = text(transform(child_joint_of(link)), origin ? *origin : *j.element);
                frame.comment = "joint " + j.name + " (" + j.type + ")";
                frame.where = at(*j.element);
            }
            spec.frames.push_back(frame);
        }
        for (int j : l.child_joints)
            if (tree_.joints[j].child != root_ && in_selection(tree_.joints[j].child))
                add_frames(spec, tree_.joints[j].child);
    }

    // The joint's origin followed by its motion.
    std::string transform(int j) const {
        const Joint& urdf = joint(j);
        std::vector<std::string> factors;
        const ::urdf::Vector3& xyz = urdf.parent_to_joint_origin_transform.position;
        if (!is_zero(xyz)) factors.push_back("T(" + decimals(xyz) + ")");
        const TiXmlElement* origin = tree_.joints[j].element->FirstChildElement("origin");
        if (const char* rpy_text = origin ? origin->Attribute("rpy") : nullptr) {
            ::urdf::Vector3 rpy;
            rpy.init(rpy_text);  // urdfdom's own reading of it, which it has accepted already
            if (!is_zero(rpy))
                factors.push_back("RPY(" + triple(exact_angle(rpy.x), exact_angle(rpy.y), exact_angle(rpy.z)) + ")");
        }
        if (is_moving(urdf.type)) factors.push_back(motion(urdf, joint_names_.at(j).first));
        std::string out;
        for (const std::string& f : factors) out += (out.empty() ? "" : " ") + f;
        return out;
    }

    // Rx(q), Rz(-q), Rot(ax, ay, az, q); Tx(q), Tu(ax, ay, az, q).
    static std::string motion(const Joint& urdf, const std::string& q) {
        const ::urdf::Vector3& a = urdf.axis;
        const bool rotation = is_rotation(urdf.type);
        const double components[3] = {a.x, a.y, a.z};
        const int nonzero = static_cast<int>(std::count_if(std::begin(components), std::end(components),
                                                           [](double c) { return c != 0; }));
        if (nonzero != 1) return fmt::format("{}({}, {})", rotation ? "Rot" : "Tu", decimals(a), q);
        const int k = components[0] != 0 ? 0 : components[1] != 0 ? 1 : 2;
        return fmt::format("{}{}({}{})", rotation ? 'R' : 'T', "xyz"[k], components[k] < 0 ? "-" : "", q);
    }

    const std::string& file_;
    const Tree& tree_;
    const ::urdf::ModelInterface& model_;
    int root_ = -1;
    std::vector<bool> selected_;
    Identifiers links_, joints_;
    using Name = std::pair<std::string, std::optional<spec::Text>>;  // the identifier, the URDF name if it differs
    std::map<int, Name> link_names_;                                 // selected links: their frames' names
    std::map<int, Name> joint_names_;                                // selected moving joints
};

}  // namespace

spec::Spec parse(const std::string& text, const std::string& file, const Selection& selection) {
    TiXmlDocument document;
    document.SetTabSize(1);  // columns count characters, as in YAML diagnostics
    document.Parse(text.c_str());
    if (document.Error())
        throw Error(Location{file, document.ErrorRow(), document.ErrorCol(), false}, Diagnostic::malformed_xml,
                    document.ErrorDesc());
    const TiXmlElement* robot = document.FirstChildElement("robot");
    const std::optional<Tree> tree = robot ? read_tree(*robot, file) : std::nullopt;
    const ::urdf::ModelInterfaceSharedPtr model = urdfdom_model(text, document, file);
    if (!tree) throw std::logic_error("urdfdom accepted a robot description whose tree is incomplete");
    return Importer(file, *tree, *model).run(*robot, selection);
}

spec::Spec load(const std::string& path, const Selection& selection) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(Location{path, 0, 0}, Diagnostic::cannot_open);
    std::ostringstream text;
    text << in.rdbuf();
    return parse(text.str(), path, selection);
}

bool is_urdf(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (extension == ".urdf" || extension == ".xml") return true;
    std::ifstream in(path);
    char first = 0;
    return static_cast<bool>(in >> first) && first == '<';
}

}  // namespace kingen::urdf
