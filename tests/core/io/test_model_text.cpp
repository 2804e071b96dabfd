#include "core/io/model_text.h"

#include <catch2/catch.hpp>

#include <vector>

using namespace mf;
using namespace mf::modeltext;
using namespace mf::text;

TEST_CASE("placement: values in index order once every index is given once", "[io][model-text]") {
    ErrorList errors("f.zsm");
    std::vector<Entry> entries;
    for (int i = 1; i >= 0; --i)
        for (int j = 2; j >= 0; --j) entries.push_back(Entry{10 + i * 3 + j, i, j, {double(i), double(j), 0, 1}});
    const auto values = placeEntries(entries, 2, 3, 1, {"surface 0", "control point", true}, errors);
    REQUIRE(values);
    REQUIRE(values->size() == 6);
    CHECK((*values)[5] == std::array<double, 4>{1, 2, 0, 1});
    CHECK((*values)[1] == std::array<double, 4>{0, 1, 0, 1});
    CHECK(errors.empty());
}

TEST_CASE("placement: out of range, twice and missing indices", "[io][model-text]") {
    ErrorList errors("face.zsm");
    std::vector<Entry> entries{{118, 3, 12, {}}, {20, 0, 0, {}}, {21, 0, 1, {}}, {25, 0, 1, {}}};
    CHECK(!placeEntries(entries, 4, 9, 3, {"surface 7", "control point", true}, errors));
    CHECK(errors.error().message ==
          "face.zsm:118: surface 7 control point (3,12) is outside the 4 x 9 net\n"
          "face.zsm:25: surface 7 control point (0,1) is given twice (first on line 21)\n"
          "face.zsm:3: surface 7 control point (0,2) is missing (34 of 36 are missing)");

    ErrorList curve("c.zcm");
    CHECK(!placeEntries({{8, 0, 0, {}}, {9, 2, 0, {}}, {10, 5, 0, {}}}, 3, 1, 4, {"curve 0", "knot", false}, curve));
    CHECK(curve.error().message == "c.zcm:10: curve 0 knot 5 is outside 0..2\nc.zcm:4: curve 0 knot 1 is missing");
}
