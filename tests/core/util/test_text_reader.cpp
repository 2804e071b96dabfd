#include "core/util/text_reader.h"

#include <catch2/catch.hpp>

#include <string>
#include <vector>

using namespace mf;
using namespace mf::text;

TEST_CASE("lines: tags, comments, blank lines and Windows line ends", "[util][text-reader]") {
    std::vector<std::string> seen, comments;
    scanLines("# Author: Xu ZHANG\r\n\n   \t\n h 34\r\nf 0 forehead\n#no blank\nu 0 6 0.183562",
              [&](const TextLine& l) { seen.push_back(std::to_string(l.number) + l.tag + "[" + std::string(l.fields) + "]"); },
              [&](int n, std::string_view c) { comments.push_back(std::to_string(n) + ":" + std::string(c)); });
    CHECK(seen == std::vector<std::string>{"4h[ 34]", "5f[ 0 forehead]", "7u[ 0 6 0.183562]"});
    CHECK(comments == std::vector<std::string>{"1:Author: Xu ZHANG", "6:no blank"});
}

TEST_CASE("fields: integers, counts, numbers and descriptions with their errors", "[util][text-reader]") {
    ErrorList errors("face.zcm");
    const TextLine line{7, 'c', " 0 4 -47.505901 +62.636185 32.970329 trailing words "};
    Fields f(line, errors);
    CHECK(f.integer("curve ID", 0, 33) == 0);
    CHECK(f.count("count", 10) == 4);
    CHECK(f.number("X") == -47.505901);
    CHECK(f.number("Y") == 62.636185);
    CHECK(f.number("Z") == 32.970329);
    CHECK(f.more());
    CHECK(f.rest() == "trailing words");
    CHECK(!f.more());
    CHECK(f.finish());
    CHECK(errors.empty());

    const TextLine bad{9, 'r', " x 40 0 999999999 99999999999999999999 1e999 nan 7 extra"};
    Fields g(bad, errors);
    CHECK(!g.integer("surface ID", 0, 20));
    CHECK(!g.integer("surface ID", 0, 20));
    CHECK(!g.count("row count", 1024));
    CHECK(!g.count("row count", 1024));
    CHECK(!g.count("row count", 1024));
    CHECK(!g.number("t"));
    CHECK(!g.number("t"));
    CHECK(g.integer("order", 2, 8) == 7);
    CHECK(!g.finish());
    CHECK(!g.number("W"));
    CHECK(errors.error().message ==
          "face.zcm:9: surface ID 'x' is not an integer\n"
          "face.zcm:9: surface ID 40 is outside 0..20\n"
          "face.zcm:9: row count is 0: it must be at least 1\n"
          "face.zcm:9: row count 999999999 is over the reader's limit of 1024\n"
          "face.zcm:9: row count 99999999999999999999 is over the reader's limit of 1024\n"
          "face.zcm:9: t '1e999' is not a finite number\n"
          "face.zcm:9: t 'nan' is not a finite number\n"
          "face.zcm:9: unexpected 'extra' at the end of the line\n"
          "face.zcm:9: the line ends before W");
}

TEST_CASE("errors past the cap are counted, not listed", "[util][text-reader]") {
    ErrorList errors("big.zsm");
    for (size_t i = 0; i < kMaxReportedErrors + 5; ++i) errors.add(static_cast<int>(i) + 1, "bad");
    const std::string text = errors.error().message;
    CHECK(std::count(text.begin(), text.end(), '\n') == static_cast<long>(kMaxReportedErrors));
    CHECK(text.ends_with("big.zsm: 5 more errors not shown"));
}
