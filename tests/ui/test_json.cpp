#include "ui/cli/json.h"

#include <catch2/catch.hpp>

#include <cmath>

using namespace mf::cli;

TEST_CASE("JSON output: nesting, commas, escapes, exact numbers", "[cli][json]") {
    JsonWriter json;
    json.beginObject().key("name").value("a \"b\"\n").key("list").beginArray().value(1).value(0.1).value(-2.5e-300);
    json.endArray()
        .key("nan")
        .value(std::nan(""))
        .key("ok")
        .value(true)
        .key("empty")
        .beginObject()
        .endObject()
        .endObject();
    CHECK(json.str() == R"({"name":"a \"b\"\n","list":[1,0.1,-2.5e-300],"nan":null,"ok":true,"empty":{}})");
}

TEST_CASE("JSON numbers read back to the same double", "[cli][json]") {
    const double value = 0.1 + 0.2;
    JsonWriter json;
    json.value(value);
    CHECK(std::stod(json.str()) == value);
}
