// The metrics JSON emitter, against hand-written output: separators, escapes and numbers.
#include "noc/eval/json_writer.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <string>

using namespace noc;

TEST_CASE("json writer nests objects and arrays with commas between members", "[eval][json]") {
    JsonWriter w;
    w.begin_object()
        .key("a")
        .value(1LL)
        .key("b")
        .begin_array()
        .value(1.5)
        .value("x")
        .begin_object()
        .end_object()
        .begin_array()
        .end_array()
        .begin_object()
        .key("n")
        .value(0LL)
        .end_object()
        .end_array()
        .key("c")
        .begin_object()
        .key("d")
        .value(-2LL)
        .key("e")
        .begin_array()
        .value(3LL)
        .end_array()
        .end_object()
        .key("f")
        .value("")
        .end_object();
    CHECK(w.str() == R"({"a":1,"b":[1.5,"x",{},[],{"n":0}],"c":{"d":-2,"e":[3]},"f":""})");
}

TEST_CASE("json writer writes empty containers and top-level arrays", "[eval][json]") {
    CHECK(JsonWriter().str().empty());
    CHECK(JsonWriter().begin_object().end_object().str() == "{}");
    CHECK(JsonWriter().begin_array().end_array().str() == "[]");
    CHECK(JsonWriter().begin_array().value(1LL).value(2LL).end_array().str() == "[1,2]");
    CHECK(JsonWriter()
              .begin_array()
              .begin_array()
              .end_array()
              .begin_array()
              .end_array()
              .end_array()
              .str() == "[[],[]]");
}

TEST_CASE("json writer escapes keys and strings", "[eval][json]") {
    JsonWriter w;
    w.begin_object()
        .key("say \"hi\"")
        .value("back\\slash")
        .key("lines")
        .value(std::string("a\nb\tc\x01") + "\x1f")
        .key("utf8")
        .value("caf\xc3\xa9 \x7f")
        .end_object();
    // Control characters as \u00XX; UTF-8 and DEL pass through, as JSON allows.
    CHECK(w.str() == "{\"say \\\"hi\\\"\":\"back\\\\slash\","
                     "\"lines\":\"a\\u000ab\\u0009c\\u0001\\u001f\","
                     "\"utf8\":\"caf\xc3\xa9 \x7f\"}");
}

TEST_CASE("json writer numbers: non-finite as null, long long exact", "[eval][json]") {
    JsonWriter w;
    w.begin_array()
        .value(std::numeric_limits<double>::quiet_NaN())
        .value(std::numeric_limits<double>::infinity())
        .value(-std::numeric_limits<double>::infinity())
        .value(0.1)
        .value(-2.0)
        .value(1e-20)
        .value(1.0 / 3.0)
        .value(std::numeric_limits<long long>::max())
        .value(std::numeric_limits<long long>::min())
        .end_array();
    // Doubles with 10 significant digits, %g style; integers in full.
    CHECK(w.str() == "[null,null,null,0.1,-2,1e-20,0.3333333333,"
                     "9223372036854775807,-9223372036854775808]");
}
