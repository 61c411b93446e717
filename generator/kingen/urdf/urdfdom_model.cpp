// Runs urdfdom with its console_bridge output captured.
#include "kingen/urdf/urdfdom_model.hpp"

#include "kingen/diagnostics.hpp"
#include "kingen/urdf/tree.hpp"

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

#include <exception>
#include <vector>

namespace kingen::urdf {
namespace {

// Keeps urdfdom's first error instead of printing it, while it lives.
class CapturedLog : public console_bridge::OutputHandler {
public:
    CapturedLog() { console_bridge::useOutputHandler(this); }
    ~CapturedLog() override { console_bridge::restorePreviousOutputHandler(); }
    CapturedLog(const CapturedLog&) = delete;
    CapturedLog& operator=(const CapturedLog&) = delete;

    void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
        if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && error.empty()) error = text;
    }

    std::string error;
};

// The names urdfdom quotes in a message, as [name] or 'name', in order.
std::vector<std::string> quoted_names(const std::string& message) {
    std::vector<std::string> names;
    for (std::size_t i = 0; i < message.size(); ++i) {
        const char close = message[i] == '[' ? ']' : message[i] == '\'' ? '\'' : '\0';
        const std::size_t end = close ? message.find(close, i + 1) : std::string::npos;
        if (end == std::string::npos) continue;
        names.push_back(message.substr(i + 1, end - i - 1));
        i = end;
    }
    return names;
}

// The element of the first name in `message` that names an element of the robot, else the file.
Location named_element(const std::string& message, const TiXmlDocument& document, const std::string& file) {
    const TiXmlElement* robot = document.FirstChildElement("robot");
    for (const std::string& name : quoted_names(message))
        for (const TiXmlElement* e = robot ? robot->FirstChildElement() : nullptr; e; e = e->NextSiblingElement())
            if (const char* own = e->Attribute("name"); own && name == own) return location(file, *e);
    return {file, 0, 0};
}

std::string trimmed(const std::string& text) {
    const std::size_t end = text.find_last_not_of(" \t\r\n");
    return end == std::string::npos ? std::string() : text.substr(0, end + 1);
}

}  // namespace

::urdf::ModelInterfaceSharedPtr urdfdom_model(const std::string& text, const TiXmlDocument& document,
                                              const std::string& file) {
    CapturedLog log;
    ::urdf::ModelInterfaceSharedPtr model;
    try {
        model = ::urdf::parseURDF(text);
    } catch (const std::exception& e) {
        log.error = e.what();
    }
    if (model) return model;
    const std::string message = log.error.empty() ? "no reason given" : trimmed(log.error);
    throw Error(named_element(message, document, file), Diagnostic::urdf_rejected, message);
}

}  // namespace kingen::urdf
