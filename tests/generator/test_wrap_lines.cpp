// Generated lines stay within 120 columns: breaks at the outermost separator, comments go on as comments.
#include "kingen/emit/wrap_lines.hpp"

#include <catch2/catch.hpp>

using kingen::emit::wrap_lines;

TEST_CASE("a short line is left alone, a long one breaks at its outermost separator", "[wrap]") {
    CHECK(wrap_lines("    const S t1 = a + b;\n") == "    const S t1 = a + b;\n");
    CHECK(wrap_lines("    x = f(aaaa, bbbb) + cccc;\n", 24) == "    x = f(aaaa, bbbb)\n        + cccc;\n");
    // Inside the call the comma is deeper than the sum: the sum breaks first.
    CHECK(wrap_lines("    x = f(aaaa, bbbb) + g(cccc, dddd);\n", 30) == "    x = f(aaaa, bbbb)\n        + g(cccc, dddd);\n");
}

TEST_CASE("a relational is no template bracket, and strings are not broken", "[wrap]") {
    CHECK(wrap_lines("    y = (t1 < eps ? aaaa : bbbb);\n", 24) == "    y = (t1 < eps ? aaaa\n        : bbbb);\n");
    CHECK(wrap_lines("    s = {\"a, b, c, d\", \"e\"};\n", 22) == "    s = {\"a, b, c, d\",\n        \"e\"};\n");
}

TEST_CASE("comments break at a space and stay comments", "[wrap]") {
    CHECK(wrap_lines("// one two three four\n", 14) == "// one two\n// three four\n");
    CHECK(wrap_lines("    // one two three\n", 16) == "    // one two\n    // three\n");
}

TEST_CASE("a line without a break point stays whole, and every line of a text is wrapped", "[wrap]") {
    CHECK(wrap_lines("    abcdefghijklmnop;\n", 10) == "    abcdefghijklmnop;\n");
    // Where no break fits, the first one past the width.
    CHECK(wrap_lines("    abcdefghijklmnop, q;\n", 10) == "    abcdefghijklmnop,\n        q;\n");
    CHECK(wrap_lines("a + b\nc + d + e\n", 6) == "a + b\nc + d\n    + e\n");
}
