#include "kingen/diagnostics.hpp"

#include <iostream>

namespace kingen {
namespace {

thread_local WarningCollector* collector = nullptr;

}  // namespace

const std::vector<DiagnosticInfo>& all_diagnostics() {
    static const std::vector<DiagnosticInfo> list = {
#define KINGEN_DIAGNOSTIC_INFO(id, severity, message) {Diagnostic::id, #id, Severity::severity, message},
        KINGEN_DIAGNOSTICS(KINGEN_DIAGNOSTIC_INFO)
#undef KINGEN_DIAGNOSTIC_INFO
    };
    return list;
}

const DiagnosticInfo& info(Diagnostic d) { return all_diagnostics().at(static_cast<std::size_t>(d)); }

std::string diagnostic_message(Diagnostic d, Severity severity, fmt::format_args args) {
    const DiagnosticInfo& i = info(d);
    if (i.severity != severity)
        throw std::logic_error(std::string("diagnostic '") + i.name + "' reported with the wrong severity");
    return fmt::vformat(i.message, args);
}

void report(const Warning& warning) {
    if (collector) collector->warnings_.push_back(warning);
    else std::cerr << "kingen: " << warning.text() << "\n";
}

WarningCollector::WarningCollector() : outer_(collector) { collector = this; }

WarningCollector::~WarningCollector() { collector = outer_; }

}  // namespace kingen
