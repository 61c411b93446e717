// emit/literal.hpp: constants and names as C and C++ literals, and no text from a robot file becomes code.
#include "kingen/emit/literal.hpp"

#include <catch2/catch.hpp>

using kingen::emit::string_literal;

TEST_CASE("string_literal escapes quotes, backslashes, question marks and every byte outside printable ASCII", "[literal]") {
    CHECK(string_literal("shoulder_pan_joint") == "\"shoulder_pan_joint\"");
    CHECK(string_literal("joint1-a1 l") == "\"joint1-a1 l\"");
    CHECK(string_literal("a\"b") == "\"a\\\"b\"");
    CHECK(string_literal("end\\") == "\"end\\\\\"");                   // a backslash cannot swallow the quote
    CHECK(string_literal("?" "?/") == "\"\\?\\?/\"");                  // no trigraph (written apart: no warning)
    CHECK(string_literal("a\nb\r\t") == "\"a\\012b\\015\\011\"");        // no line break in the literal
    CHECK(string_literal("\xc3\xa9" "1") == "\"\\303\\2511\"");          // octal stops after 3 digits: 1 stays a 1
    CHECK(string_literal(std::string("a\0b", 3)) == "\"a\\000b\"");
    CHECK(string_literal("") == "\"\"");
}

TEST_CASE("double_literal writes a double, never an int", "[literal]") {
    CHECK(kingen::emit::double_literal(GiNaC::ex(12)) == "12.0");
    CHECK(kingen::emit::double_literal(GiNaC::numeric(1, 4)) == "0.25");
}
