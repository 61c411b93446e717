// The chain specification as written: plain text fields, each with the location it came from.
#pragma once

#include "kingen/error.hpp"

#include <optional>
#include <string>
#include <vector>

namespace kingen::spec {

// A scalar from the spec file. Expressions stay text here; the model builder parses them.
struct Text {
    std::string value;
    Location where;
};

struct Parameter {
    Text name;
    Text value;  // an expression without joints
};

struct Joint {
    Text name;
    Text type;  // "revolute" or "prismatic"
    std::optional<Text> lower, upper;
    Location where;
};

struct Frame {
    Text name;
    Text parent;
    Text transform;  // product of elementary transforms; empty means identity
    Location where;
};

struct Point {
    Text name;
    Text frame;
    Text at[3];
    Location where;
};

struct DhRow {
    std::optional<Text> joint, type, frame, theta, d, a, alpha, offset;
    Location where;
};

struct DhTable {
    Text convention;  // "standard" or "modified"
    Text parent;
    std::vector<DhRow> rows;
    std::optional<Frame> tool;  // its parent is the last row's frame
    Location where;
};

struct Spec {
    std::string file;
    Text name;
    std::string description;
    std::vector<Parameter> parameters;
    std::vector<Joint> joints;
    std::vector<Frame> frames;
    std::vector<DhTable> dh;
    std::vector<Point> points;
};

}  // namespace kingen::spec
