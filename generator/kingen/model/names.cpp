#include "kingen/model/names.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>
#include <regex>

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

bool is_c_reserved(const std::string& name) {
    static const char* const names[] = {
        "restrict", "NULL", "errno", "assert", "offsetof", "EOF", "BUFSIZ", "FILENAME_MAX", "FOPEN_MAX", "L_tmpnam",
        "TMP_MAX", "stdin", "stdout", "stderr", "EXIT_SUCCESS", "EXIT_FAILURE", "RAND_MAX", "MB_CUR_MAX", "MB_LEN_MAX",
        "CHAR_BIT", "CLOCKS_PER_SEC", "NAN", "INFINITY", "HUGE_VAL", "HUGE_VALF", "HUGE_VALL", "MATH_ERRNO",
        "MATH_ERREXCEPT", "math_errhandling", "isnan", "isinf", "isfinite", "isnormal", "signbit", "fpclassify",
        "isgreater", "isgreaterequal", "isless", "islessequal", "islessgreater", "isunordered", "setjmp", "va_start",
        "va_arg", "va_end", "va_copy", "complex", "imaginary", "NDEBUG", "main"};
    if (std::find(std::begin(names), std::end(names), name) != std::end(names)) return true;
    // The C library's macro families: errno values, limits, float.h, math.h, signals, locales, stdint.h, stdio.h.
    static const std::regex families(
        "E[0-9A-Z].*|(S?CHAR|UCHAR|SHRT|USHRT|INT|UINT|LONG|ULONG|LLONG|ULLONG|WCHAR|WINT|SIZE|PTRDIFF|SIG_ATOMIC)_(MAX|MIN)|"
        "(FLT|DBL|LDBL|DECIMAL)_[A-Z0-9_]+|M_[A-Z0-9_]+|FP_[A-Z0-9_]+|SIG_?[A-Z].*|LC_[A-Z].*|U?INT[A-Z0-9_]*_(MAX|MIN|C)|"
        "(PRI|SCN)[a-zX].*|SEEK_[A-Z]+");
    return std::regex_match(name, families);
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
