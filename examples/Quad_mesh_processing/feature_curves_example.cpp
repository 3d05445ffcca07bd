// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature curves of a point cloud: sample a cube (no normals, no
// connectivity), extract its sharp edges as cubic B-splines, and segment the
// points into feature-aligned regions.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Quad_mesh_processing/extract_feature_curves.h>
#include <CGAL/Quad_mesh_processing/feature_aligned_segmentation.h>

#include <cstdlib>
#include <iostream>
#include <random>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace QMP = CGAL::Quad_mesh_processing;

int main()
{
  // 20000 random points on the unit cube, with a little noise
  std::mt19937 gen(1);
  std::uniform_real_distribution<double> u(0., 1.), noise(-0.002, 0.002);
  std::vector<Point> points;
  for(int i = 0; i < 20000; ++i)
  {
    int f = int(u(gen) * 6) % 6;
    double c[3];
    c[f / 2] = f % 2;
    c[(f / 2 + 1) % 3] = u(gen);
    c[(f / 2 + 2) % 3] = u(gen);
    points.push_back(Point(c[0] + noise(gen), c[1] + noise(gen), c[2] + noise(gen)));
  }

  // all parameters have defaults derived from the point spacing; here the
  // knot insertion tolerance of the B-splines is set explicitly, and the
  // per-point stages run in parallel when TBB is available
  QMP::Feature_curves_3<K> result = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(
    points, QMP::parameters::spline_tolerance(0.005).random_seed(42));

  std::cout << result.curves.size() << " curves, " << result.corners.size() << " corners (tau = " << result.tau
            << ", " << result.candidates << " candidates, " << result.edge_points << " edge points)\n";
  for(std::size_t i = 0; i < result.curves.size(); ++i)
  {
    const QMP::Bspline_curve_3<K>& c = result.curves[i];
    std::cout << "  curve " << i << ": " << c.control_points().size() << " control points, from " << c(0.) << " to "
              << c(1.) << "\n";
  }

  std::vector<std::size_t> region;
  std::size_t n = QMP::segment_along_feature_curves(points, result.sampled_curves(0.02), region);
  std::cout << n << " feature-aligned regions\n";
  return (result.curves.size() == 12 && n == 6) ? EXIT_SUCCESS : EXIT_FAILURE;
}
