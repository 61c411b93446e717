// Reads the link tree of a URDF document and checks that it is one tree.
#include "kingen/urdf/tree.hpp"

#include "kingen/diagnostics.hpp"

#include <fmt/format.h>

#include <map>
#include <set>

namespace kingen::urdf {
namespace {

const char* attribute(const TiXmlElement* element, const char* name) {
    return element ? element->Attribute(name) : nullptr;
}

// Index of each name, reporting the second element of a name given twice.
template <typename Item>
std::map<std::string, int> index(const std::vector<Item>& items, const char* kind, const std::string& file) {
    std::map<std::string, int> at;
    for (std::size_t i = 0; i < items.size(); ++i) {
        const auto [first, fresh] = at.emplace(items[i].name, static_cast<int>(i));
        if (!fresh)
            throw Error(location(file, *items[i].element), Diagnostic::duplicate_name, kind, items[i].name,
                        items[first->second].element->Row());
    }
    return at;
}

template <typename Item>
int named(const std::vector<Item>& items, const std::string& name) {
    for (std::size_t i = 0; i < items.size(); ++i)
        if (items[i].name == name) return static_cast<int>(i);
    return -1;
}

class Reader {
public:
    Reader(Tree& tree, const std::string& file) : tree_(tree), file_(file) {}

    void connect() {
        const std::map<std::string, int> links = index(tree_.links, "link", file_);
        index(tree_.joints, "joint", file_);
        for (std::size_t j = 0; j < tree_.joints.size(); ++j) {
            TreeJoint& joint = tree_.joints[j];
            joint.parent = end(joint, "parent", links);
            joint.child = end(joint, "child", links);
            TreeLink& child = tree_.links[joint.child];
            if (child.parent_joint >= 0) {
                const TreeJoint& first = tree_.joints[child.parent_joint];
                throw Error(location(file_, *joint.element->FirstChildElement("child")), Diagnostic::urdf_two_parents,
                            child.name, first.name, first.element->Row(), joint.name);
            }
            child.parent_joint = static_cast<int>(j);
            tree_.links[joint.parent].child_joints.push_back(static_cast<int>(j));
        }
    }

    // A link whose chain of parents comes back to it is on a cycle; it is reported at the cycle's joint that
    // comes last in the document, the one that closes it.
    void check_cycles() const {
        for (std::size_t start = 0; start < tree_.links.size(); ++start) {
            std::set<int> seen;
            int link = static_cast<int>(start);
            while (link >= 0 && seen.insert(link).second) {
                const int joint = tree_.links[link].parent_joint;
                link = joint < 0 ? -1 : tree_.joints[joint].parent;
            }
            if (link >= 0) cycle_through(link);
        }
    }

    void find_root() {
        for (std::size_t l = 0; l < tree_.links.size(); ++l) {
            if (tree_.links[l].parent_joint >= 0) continue;
            if (tree_.root >= 0) {
                const TreeLink& first = tree_.links[tree_.root];
                throw Error(location(file_, *tree_.links[l].element), Diagnostic::urdf_two_roots, first.name,
                            first.element->Row(), tree_.links[l].name);
            }
            tree_.root = static_cast<int>(l);
        }
    }

private:
    int end(const TreeJoint& joint, const char* which, const std::map<std::string, int>& links) const {
        const TiXmlElement* element = joint.element->FirstChildElement(which);
        const std::string name = attribute(element, "link");
        const auto found = links.find(name);
        if (found == links.end())
            throw Error(location(file_, *element), Diagnostic::urdf_unknown_link, joint.name, which, name);
        return found->second;
    }

    [[noreturn]] void cycle_through(int on_cycle) const {
        std::vector<int> joints;  // child to parent
        int link = on_cycle;
        do {
            joints.push_back(tree_.links[link].parent_joint);
            link = tree_.joints[joints.back()].parent;
        } while (link != on_cycle);
        std::size_t last = 0;
        for (std::size_t i = 0; i < joints.size(); ++i)
            if (joints[i] > joints[last]) last = i;
        // Parent to child, from the closing joint's child round to it again.
        std::string path;
        for (std::size_t k = 0; k <= joints.size(); ++k) {
            const TreeJoint& joint = tree_.joints[joints[(last + joints.size() - k % joints.size()) % joints.size()]];
            path += (k ? " -> " : "") + tree_.links[joint.child].name;
        }
        const TreeJoint& closing = tree_.joints[joints[last]];
        throw Error(location(file_, *closing.element), Diagnostic::urdf_cycle, closing.name, path);
    }

    Tree& tree_;
    const std::string& file_;
};

}  // namespace

Location location(const std::string& file, const TiXmlBase& node) { return {file, node.Row(), node.Column(), false}; }

int Tree::link(const std::string& name) const { return named(links, name); }

int Tree::joint(const std::string& name) const { return named(joints, name); }

std::optional<Tree> read_tree(const TiXmlElement& robot, const std::string& file) {
    // `element`'s attribute `name`, reported at `at` (`element` itself if it is there) as `what`'s when it is missing.
    const auto required = [&](const TiXmlElement* element, const TiXmlElement& at, const std::string& what,
                              const char* name) {
        const char* value = attribute(element, name);
        if (!value)
            throw Error(location(file, element ? *element : at), Diagnostic::urdf_missing_attribute, what, name);
        return value;
    };
    Tree tree;
    for (const TiXmlElement* e = robot.FirstChildElement("link"); e; e = e->NextSiblingElement("link"))
        tree.links.push_back({required(e, *e, "a <link>", "name"), e, -1, {}});
    for (const TiXmlElement* e = robot.FirstChildElement("joint"); e; e = e->NextSiblingElement("joint")) {
        const std::string name = required(e, *e, "a <joint>", "name");
        const std::string type = required(e, *e, "joint '" + name + "'", "type");
        for (const char* end : {"parent", "child"})
            required(e->FirstChildElement(end), *e, "the <" + std::string(end) + "> of joint '" + name + "'", "link");
        tree.joints.push_back({name, type, e, -1, -1});
    }
    if (tree.links.empty()) return std::nullopt;
    Reader reader(tree, file);
    reader.connect();
    reader.check_cycles();
    reader.find_root();
    return tree;
}

}  // namespace kingen::urdf
