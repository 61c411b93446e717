#include "kingen/model/names.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace kingen::model {

bool is_cpp_keyword(const std::string& name) {
    static const char* const keywords[] = {
        "alignas", "alignof", "and", "and_eq", "asm", "auto", "bitand", "bitor", "bool", "break", "case", "catch",
        "char", "char8_t", "char16_t", "char32_t", "class", "compl", "concept", "const", "consteval", "constexpr",
        "constinit", "const_cast", "continue", "co_await", "co_return", "co_yield", "decltype", "default", "delete",
        "do", "double", "dynamic_cast", "else", "enum", "explicit", "export", "extern", "false", "float", "for",
        "friend", "goto", "if", "inline", "int", "long", "mutable", "namespace", "new", "noexcept", "not", "not_eq",
        "nullptr", "operator", "or", "or_eq", "private", "protected", "public", "register", "reinterpret_cast",
        "requires", "return", "short", "signed", "sizeof", "static", "static_assert", "static_cast", "struct",
        "switch", "template", "this", "thread_local", "throw", "true", "try", "typedef", "typeid", "typename",
        "union", "unsigned", "using", "virtual", "void", "volatile", "wchar_t", "while", "xor", "xor_eq"};
    return std::find(std::begin(keywords), std::end(keywords), name) != std::end(keywords);
}

bool is_valid_name(const std::string& name) {
    if (name.empty()) return false;
    if (!(std::isalpha(static_cast<unsigned char>(name[0])) || name[0] == '_')) return false;
    for (char c : name)
        if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
    if (name.find("__") != std::string::npos) return false;
    if (name[0] == '_' && name.size() > 1 && std::isupper(static_cast<unsigned char>(name[1]))) return false;
    return !is_cpp_keyword(name);
}

const std::vector<std::string>& reserved_namespaces() {
    static const std::vector<std::string> used = {"std", "Eigen", "xsimd", "detail"};
    return used;
}

bool is_reserved_namespace(const std::string& name) {
    const std::vector<std::string>& used = reserved_namespaces();
    return std::find(used.begin(), used.end(), name) != used.end();
}

}  // namespace kingen::model
