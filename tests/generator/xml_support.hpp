// Reading kingen's SVG and HTML output in the tests with a real XML parser (TinyXML, as urdfdom uses): the document,
// its elements by tag and class, and numeric attributes.
#pragma once

#include <Eigen/Core>
#include <tinyxml.h>

#include <cstdlib>
#include <functional>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace kingen::test {

// The parsed document; throws std::runtime_error with TinyXML's message and place when `text` is not XML.
inline std::unique_ptr<TiXmlDocument> parse_xml(const std::string& text) {
    auto doc = std::make_unique<TiXmlDocument>();
    doc->Parse(text.c_str(), nullptr, TIXML_ENCODING_UTF8);
    if (doc->Error()) {
        std::ostringstream message;
        message << "not XML: " << doc->ErrorDesc() << " at line " << doc->ErrorRow() << ", column " << doc->ErrorCol();
        throw std::runtime_error(message.str());
    }
    return doc;
}

inline std::string attribute(const TiXmlElement& e, const char* name) {
    const char* value = e.Attribute(name);
    return value ? value : "";
}

// An attribute read as a number, the whole of it; throws when it is missing or not a number.
inline double number_attribute(const TiXmlElement& e, const char* name) {
    const std::string text = attribute(e, name);
    char* end = nullptr;
    const double value = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') throw std::runtime_error(std::string("attribute ") + name + " = '" + text + "' is not a number");
    return value;
}

// A <line>'s ends.
inline Eigen::Vector2d line_start(const TiXmlElement& line) { return {number_attribute(line, "x1"), number_attribute(line, "y1")}; }
inline Eigen::Vector2d line_end(const TiXmlElement& line) { return {number_attribute(line, "x2"), number_attribute(line, "y2")}; }

// Whether the element's class attribute lists `name`.
inline bool has_class(const TiXmlElement& e, const std::string& name) {
    std::istringstream classes(attribute(e, "class"));
    for (std::string c; classes >> c;)
        if (c == name) return true;
    return false;
}

inline std::vector<const TiXmlElement*> children(const TiXmlElement& e, const std::string& tag = "") {
    std::vector<const TiXmlElement*> out;
    for (const TiXmlElement* c = e.FirstChildElement(); c; c = c->NextSiblingElement())
        if (tag.empty() || c->ValueStr() == tag) out.push_back(c);
    return out;
}

// Every element below `root` (itself included), in document order, that `keep` accepts.
inline std::vector<const TiXmlElement*> descendants(const TiXmlElement& root, const std::function<bool(const TiXmlElement&)>& keep) {
    std::vector<const TiXmlElement*> out;
    std::function<void(const TiXmlElement&)> visit = [&](const TiXmlElement& e) {
        if (keep(e)) out.push_back(&e);
        for (const TiXmlElement* c : children(e)) visit(*c);
    };
    visit(root);
    return out;
}

inline std::vector<const TiXmlElement*> by_class(const TiXmlElement& root, const std::string& name) {
    return descendants(root, [&](const TiXmlElement& e) { return has_class(e, name); });
}

inline std::vector<const TiXmlElement*> by_tag(const TiXmlElement& root, const std::string& tag) {
    return descendants(root, [&](const TiXmlElement& e) { return e.ValueStr() == tag; });
}

}  // namespace kingen::test
