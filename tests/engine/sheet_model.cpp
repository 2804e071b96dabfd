#include "tests/engine/sheet_model.h"

#include "tests/support/random_shapes.h"

namespace mf::test {

std::vector<Surface<double>> sheetModel() {
    std::mt19937 rng(81);
    std::uniform_real_distribution<double> weight(0.5, 2.0), bump(-0.15, 0.15);
    std::vector<Surface<double>> surfaces;
    const int degrees[][2] = {{3, 3}, {3, 3}, {2, 3}, {3, 1}, {3, 3}, {2, 2}};
    for (int k = 0; k < 6; ++k) {
        Surface<double> s;
        s.degreeU = degrees[k][0];
        s.degreeV = degrees[k][1];
        s.rows = s.degreeU + 3 + k % 3;
        s.cols = s.degreeV + 4;
        s.knotsU = test::randomClampedKnots(rng, s.rows, s.degreeU);
        s.knotsV = test::randomClampedKnots(rng, s.cols, s.degreeV, 2.0, 5.0);
        for (int i = 0; i < s.rows; ++i)
            for (int j = 0; j < s.cols; ++j) {
                const Vec3<double> p(3.0 * k + i, j * 1.3, 0.4 * std::sin(i + k) * std::cos(j) + bump(rng));
                s.controlPoints.push_back(homogeneous(p, weight(rng)));
            }
        surfaces.push_back(s);
    }
    return surfaces;
}

}  // namespace mf::test
