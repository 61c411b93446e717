// The links and joints of a URDF document as written, in document order, checked to form one tree.
#pragma once

#include "kingen/error.hpp"

#include <tinyxml.h>

#include <optional>
#include <string>
#include <vector>

namespace kingen::urdf {

// Where a node of the document starts (TinyXML rows and columns are 1-based). Not verbatim: a value taken from
// an element is not that element's text.
Location location(const std::string& file, const TiXmlBase& node);

struct TreeLink {
    std::string name;
    const TiXmlElement* element;
    int parent_joint = -1;          // index into Tree::joints; -1 for the root
    std::vector<int> child_joints;  // in document order
};

struct TreeJoint {
    std::string name, type;
    const TiXmlElement* element;
    int parent = -1, child = -1;  // indices into Tree::links
};

struct Tree {
    std::vector<TreeLink> links;
    std::vector<TreeJoint> joints;  // in document order, the order ROS lists them in
    int root = -1;

    int link(const std::string& name) const;  // -1 if there is none
    int joint(const std::string& name) const;
};

// The tree of the <robot> element. Throws kingen::Error at the offending element for a link or joint without its
// name, type or parent or child link (urdfdom accepts a lone link without a name), a duplicate link or joint name,
// a joint naming an unknown link, a link with two parent joints, a cycle and a second root. Nothing when there is
// no link: urdfdom reports that.
std::optional<Tree> read_tree(const TiXmlElement& robot, const std::string& file);

}  // namespace kingen::urdf
