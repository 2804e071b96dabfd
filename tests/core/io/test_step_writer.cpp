#include "core/util/atomic_file.h"
#include "core/io/step_text.h"
#include "core/io/step_writer.h"
#include "tests/core/io/cad_test_models.h"

#include <catch2/catch.hpp>

#include <filesystem>
#include <regex>

using namespace mf;

TEST_CASE("STEP strings: quotes and backslashes doubled, non-ASCII in X2 or X4 escapes", "[step]") {
    CHECK(step::string("Left Eye") == "'Left Eye'");
    CHECK(step::string("the face's nose") == "'the face''s nose'");
    CHECK(step::string("a\\b") == "'a\\\\b'");
    CHECK(step::string("Lèvre") == "'L\\X2\\00E8\\X0\\vre'");
    CHECK(step::string("\xF0\x9F\x99\x82!") == "'\\X4\\0001F642\\X0\\!'");
    CHECK(step::string("\xE8t\xE9") == "'\\X2\\00E8\\X0\\t\\X2\\00E9\\X0\\'");  // not UTF-8: Latin-1
    CHECK(step::string("") == "''");
}

TEST_CASE("STEP: header, centimetres, product and shell structure", "[step]") {
    auto text = formatStep(test::exportOf(test::sheetModel(false)));
    REQUIRE(text.ok());
    const std::string& t = *text;
    CHECK(t.rfind("ISO-10303-21;\nHEADER;\n", 0) == 0);
    CHECK(t.find("FILE_NAME('face.out','2025-01-31T12:34:56',('MimicFace')") != std::string::npos);
    CHECK(t.find("FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));") != std::string::npos);
    CHECK(t.find("(LENGTH_UNIT() NAMED_UNIT(*) SI_UNIT(.CENTI.,.METRE.))") != std::string::npos);
    CHECK(t.find("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(1.E-07)") != std::string::npos);
    for (const char* entity : {"PRODUCT(", "PRODUCT_DEFINITION(", "SHAPE_DEFINITION_REPRESENTATION(", "OPEN_SHELL(",
                               "SHELL_BASED_SURFACE_MODEL(", "MANIFOLD_SURFACE_SHAPE_REPRESENTATION(",
                               "SHAPE_REPRESENTATION_RELATIONSHIP('surfaces'"})
        CHECK(test::countOf(t, std::string("=") + entity) == 1);
    CHECK(test::countOf(t, "GEOMETRIC_CURVE_SET") == 0);  // no curves given
    const std::string end = "ENDSEC;\nEND-ISO-10303-21;\n";
    REQUIRE(t.size() > end.size());
    CHECK(t.substr(t.size() - end.size()) == end);
}

TEST_CASE("STEP: a polynomial surface as B_SPLINE_SURFACE_WITH_KNOTS, knots with multiplicities", "[step]") {
    auto text = formatStep(test::exportOf(test::sheetModel(false)));
    REQUIRE(text.ok());
    // Degrees 3, 3; 5 rows of 4 control points; u knots 0 (x4), 0.5, 1 (x4); v -1 (x4), 2 (x4).
    const std::regex surface(
        R"(B_SPLINE_SURFACE_WITH_KNOTS\('Sheet',3,3,\((\(#\d+,#\d+,#\d+,#\d+\),){4}\(#\d+,#\d+,#\d+,#\d+\)\),)"
        R"(\.UNSPECIFIED\.,\.F\.,\.F\.,\.F\.,\(4,1,4\),\(4,4\),\(0\.,0\.5,1\.\),\(-1\.,2\.\),\.UNSPECIFIED\.\);)");
    CHECK(std::regex_search(*text, surface));
    CHECK(test::countOf(*text, "RATIONAL_B_SPLINE_SURFACE") == 0);
    // The face: named, on that surface, same sense, one loop of four edges.
    CHECK(std::regex_search(*text, std::regex(R"(ADVANCED_FACE\('Sheet',\(#\d+\),#\d+,\.T\.\);)")));
    CHECK(test::countOf(*text, "=EDGE_CURVE(") == 4);
    CHECK(test::countOf(*text, "=VERTEX_POINT(") == 4);
    CHECK(test::countOf(*text, "=ORIENTED_EDGE('',*,*,") == 4);
    CHECK(test::countOf(*text, ",.F.);\n") >= 2);  // the v1 and u0 sides run backwards
}

TEST_CASE("STEP: a rational surface as the complex instance with its weights", "[step]") {
    auto text = formatStep(test::exportOf(test::sheetModel(true)));
    REQUIRE(text.ok());
    // Partial entities in alphabetical order; weights row by row (u), 2 at control point (2, 1).
    const std::regex complex(
        R"(=\(BOUNDED_SURFACE\(\) B_SPLINE_SURFACE\(3,3,\(.*\),\.UNSPECIFIED\.,\.F\.,\.F\.,\.F\.\) )"
        R"(B_SPLINE_SURFACE_WITH_KNOTS\(\(4,1,4\),\(4,4\),\(0\.,0\.5,1\.\),\(-1\.,2\.\),\.UNSPECIFIED\.\) )"
        R"(GEOMETRIC_REPRESENTATION_ITEM\(\) RATIONAL_B_SPLINE_SURFACE\(\(\(1\.,1\.,1\.,1\.\),\(1\.,1\.,1\.,1\.\),)"
        R"(\(1\.,2\.,1\.,1\.\),\(1\.,1\.,1\.,1\.\),\(1\.,1\.,1\.,1\.\)\)\) REPRESENTATION_ITEM\('Sheet'\) SURFACE\(\)\);)");
    CHECK(std::regex_search(*text, complex));
    // The Cartesian control point, not the homogeneous one: (2, 1, 0.2) with weight 2.
    CHECK(text->find("CARTESIAN_POINT('',(2.,1.,0.2))") != std::string::npos);
}

TEST_CASE("STEP: the generic face, 21 named faces in id order and 34 named curves", "[step]") {
    const SurfaceModel surfaces = test::genericFaceSurfaces();
    const CurveModel curves = test::genericFaceCurves();
    auto text = formatStep(test::exportOf(surfaces, &curves));
    REQUIRE(text.ok());
    CHECK(test::countOf(*text, "=ADVANCED_FACE(") == 21);
    size_t at = 0;
    for (const SurfaceFeature& f : surfaces.features) {
        const size_t next = text->find("=ADVANCED_FACE(" + step::string(f.description), at);
        CHECK(next != std::string::npos);
        CHECK(next >= at);
        at = next;
    }
    for (const CurveFeature& f : curves.features)
        CHECK(text->find("=B_SPLINE_CURVE_WITH_KNOTS(" + step::string(f.description) + ",3,(") != std::string::npos);
    CHECK(test::countOf(*text, "=GEOMETRIC_CURVE_SET('curves',(") == 1);
    CHECK(test::countOf(*text, "=GEOMETRICALLY_BOUNDED_WIREFRAME_SHAPE_REPRESENTATION(") == 1);
    // The eyes and lips collapse at u = u0 and u1: those sides are left out, 2 edges each.
    CHECK(test::countOf(*text, "=EDGE_CURVE(") == 17 * 4 + 4 * 2);
    // Closed curves (the eyes) say so.
    CHECK(text->find("=B_SPLINE_CURVE_WITH_KNOTS('Left Eye',3,(") != std::string::npos);
}

TEST_CASE("STEP: --surfaces exports only the selection, in id order", "[step]") {
    const SurfaceModel surfaces = test::genericFaceSurfaces();
    auto text = formatStep(test::exportOf(surfaces, nullptr, {16, 8}));
    REQUIRE(text.ok());
    CHECK(test::countOf(*text, "=ADVANCED_FACE(") == 2);
    const size_t eye = text->find("=ADVANCED_FACE('Left Eye'"), nose = text->find("=ADVANCED_FACE('Nose'");
    REQUIRE(eye != std::string::npos);
    REQUIRE(nose != std::string::npos);
    CHECK(eye < nose);
}

TEST_CASE("STEP: an invalid model is refused and nothing is written", "[step]") {
    SurfaceModel surfaces = test::sheetModel(false);
    CadExport cad = test::exportOf(surfaces);
    surfaces.features[0].surface.knotsU[4] = 2;  // decreasing knots, after the export was prepared
    const std::string path = test::scratchPath("refused.stp");
    const Status s = writeStep(path, cad);
    REQUIRE_FALSE(s.ok());
    CHECK(s.message() == path +
                             ": surface 0: u knots: knot 5 (1) is less than knot 4 (2): knots must be non-decreasing"
                             " (nothing written)");
    CHECK_FALSE(std::filesystem::exists(path));
    CHECK_FALSE(formatStep(CadExport{}).ok());  // nothing selected
}

TEST_CASE("STEP: written atomically, the text formatStep gives", "[step]") {
    const SurfaceModel model = test::sheetModel(true);  // outlives the export, which points into it
    const CadExport cad = test::exportOf(model);
    const std::string path = test::scratchPath("sheet.stp");
    REQUIRE(writeStep(path, cad).ok());
    CHECK(readTextFile(path).value() == formatStep(cad).value());
}
