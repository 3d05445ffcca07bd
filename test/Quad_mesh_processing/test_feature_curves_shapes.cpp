// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature curves from analytic point sets (seed chapter 3): a cube, two
// planes at 90 and 135 degrees, a closed cylinder with sharp rims, a sphere
// and a smooth blob; plus the feature-aligned segmentation of the cube.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Quad_mesh_processing/extract_feature_curves.h>
#include <CGAL/Quad_mesh_processing/feature_aligned_segmentation.h>
#include <CGAL/Quad_mesh_processing/feature_curve_accuracy.h>
#include "feature_test_util.h"

#include <cmath>
#include <cstdlib>
#include <functional>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_feature_test;

static void test_cube(std::size_t n, double noise, double corner_tol, double max_tol)
{
  const std::string tag = "cube " + std::to_string(n) + " points, noise " + str(noise) + ": ";
  std::vector<Point> pts = cube_points(n, noise, 7);
  QMP::Feature_curves_3<K> r = QMP::extract_feature_curves(pts);
  std::vector<Point> truth_corners;
  std::vector<Polyline> truth = cube_edges(truth_corners);
  expect(r.curves.size() == 12, tag + "12 curves, got " + std::to_string(r.curves.size()));
  expect(r.corners.size() == 8, tag + "8 corners, got " + std::to_string(r.corners.size()));
  double ce = max_corner_error(r.corners, truth_corners);
  expect(ce < corner_tol, tag + "every true corner has a corner within " + str(corner_tol) + ", worst " + str(ce));
  std::size_t free_ends = 0;
  for(const auto& cc : r.curve_corners) free_ends += (cc[0] < 0) + (cc[1] < 0);
  expect(free_ends == 0, tag + "every curve ends at corners, free ends: " + std::to_string(free_ends));
  const double dB = std::sqrt(3.);
  QMP::Feature_accuracy acc = QMP::feature_accuracy<K>(all_samples(r, 0.002), r.corners, truth, truth_corners, dB);
  expect(acc.max * dB < max_tol, tag + "max curve-to-edge distance < " + str(max_tol) + ", got " + str(acc.max * dB));
  expect(acc.coverage[1] > 0.98, tag + "coverage at 0.01 d_B > 0.98, got " + str(acc.coverage[1]));
  expect(acc.precision[1] > 0.98, tag + "precision at 0.01 d_B > 0.98, got " + str(acc.precision[1]));
  expect(acc.corner_recall == 1. && acc.corner_precision == 1.,
         tag + "corner precision/recall 1, got " + str(acc.corner_precision) + "/" + str(acc.corner_recall));
  std::cout << tag << "mean " << acc.mean << " rms " << acc.rms << " max " << acc.max << " (d_B)" << std::endl;

  if(noise == 0)
  {
    // segmentation: the six faces
    std::vector<std::size_t> region;
    std::size_t n = QMP::segment_along_feature_curves(pts, r.sampled_curves(0.01), region);
    expect(n == 6, "cube segmentation: 6 regions, got " + std::to_string(n));
    // each region is one face: points with the same label share the face
    std::vector<std::set<int>> faces(n);
    for(std::size_t i = 0; i < pts.size(); ++i)
    {
      const Point& p = pts[i];
      int f = -1;
      for(int a = 0; a < 3 && f < 0; ++a)
        for(int s = 0; s < 2; ++s)
          if(std::abs(p[a] - s) < 1e-12 && std::abs(p[(a + 1) % 3] - 0.5) < 0.45 && std::abs(p[(a + 2) % 3] - 0.5) < 0.45)
            f = 2 * a + s;
      if(f >= 0 && region[i] < n) faces[region[i]].insert(f);
    }
    bool one_face_each = true;
    for(const auto& s : faces) one_face_each = one_face_each && s.size() == 1;
    expect(one_face_each, "cube segmentation: each region holds points of exactly one face (away from edges)");
  }
}

static void test_two_planes(double angle_deg)
{
  const std::string tag = "two planes at " + str(angle_deg) + " degrees: ";
  std::vector<Point> pts = two_planes_points(16000, angle_deg, 0., 11);
  QMP::Feature_curves_3<K> r = QMP::extract_feature_curves(pts);
  expect(r.curves.size() == 1, tag + "1 curve, got " + std::to_string(r.curves.size()));
  std::vector<Polyline> truth = {{Point(0, 0, 0), Point(1, 0, 0)}};
  std::vector<Point> none;
  const double dB = std::sqrt(1. + 1. + 1.);
  QMP::Feature_accuracy acc = QMP::feature_accuracy<K>(all_samples(r, 0.002), none, truth, none, dB);
  expect(acc.max * dB < 0.005, tag + "max distance to the crease < 0.005, got " + str(acc.max * dB));
  expect(acc.coverage[1] > 0.9, tag + "coverage at 0.01 d_B > 0.9, got " + str(acc.coverage[1]));
}

static void test_cylinder()
{
  const std::string tag = "cylinder with sharp rims: ";
  const double rho = 0.5, H = 1.;
  Sampler s(5, 0.);
  std::vector<Point> pts;
  const double side = 2 * M_PI * rho * H, cap = M_PI * rho * rho;
  for(int i = 0; i < 16000; ++i)
  {
    double w = s() * (side + 2 * cap);
    if(w < side)
    {
      double a = 2 * M_PI * s();
      pts.push_back(Point(rho * std::cos(a), rho * std::sin(a), H * s()));
    }
    else
    {
      double a = 2 * M_PI * s(), rr = rho * std::sqrt(s());
      pts.push_back(Point(rr * std::cos(a), rr * std::sin(a), w < side + cap ? 0. : H));
    }
  }
  // the default knot insertion tolerance is s_max / 10, checked between nodal
  // values only: expect twice that bound, then a tight explicit tolerance
  QMP::Feature_curves_3<K> r0 = QMP::extract_feature_curves(pts);
  double worst0 = 0;
  auto rim_distance = [&](const Point& p) {
    double d0 = std::hypot(std::hypot(p.x(), p.y()) - rho, p.z()), d1 = std::hypot(std::hypot(p.x(), p.y()) - rho, p.z() - H);
    return (std::min)(d0, d1);
  };
  for(const Point& p : all_samples(r0, 0.002)) worst0 = (std::max)(worst0, rim_distance(p));
  expect(r0.curves.size() == 2 && worst0 < 0.2 * r0.max_segment_length,
         tag + "default tolerance: 2 curves within s_max/5 = " + str(0.2 * r0.max_segment_length) + ", got " +
         std::to_string(r0.curves.size()) + " curves, max " + str(worst0));
  QMP::Feature_curves_3<K> r = QMP::extract_feature_curves(pts, QMP::parameters::spline_tolerance(0.002));
  std::size_t closed = 0;
  for(bool c : r.closed) closed += c;
  expect(r.curves.size() == 2, tag + "2 curves, got " + std::to_string(r.curves.size()));
  expect(closed == 2, tag + "both closed, got " + std::to_string(closed));
  expect(r.corners.empty(), tag + "no corners, got " + std::to_string(r.corners.size()));
  double worst = 0;
  for(const Point& p : all_samples(r, 0.002)) worst = (std::max)(worst, rim_distance(p));
  expect(worst < 0.005, tag + "spline_tolerance(0.002): max distance to the rims < 0.005, got " + str(worst));
}

static void test_smooth(const std::string& name, const std::function<double(double, double, double)>& radius)
{
  Sampler s(3, 0.);
  std::vector<Point> pts;
  std::normal_distribution<double> g;
  for(int i = 0; i < 8000; ++i)
  {
    double x = g(s.gen), y = g(s.gen), z = g(s.gen), l = std::sqrt(x * x + y * y + z * z);
    x /= l; y /= l; z /= l;
    double rr = radius(x, y, z);
    pts.push_back(Point(rr * x, rr * y, rr * z));
  }
  QMP::Feature_curves_3<K> r = QMP::extract_feature_curves(pts);
  expect(r.curves.empty(), name + ": no feature curve, got " + std::to_string(r.curves.size()));
  std::vector<std::size_t> region;
  std::size_t n = QMP::segment_along_feature_curves(pts, r.sampled_curves(0.01), region);
  expect(n == 1, name + ": segmentation without curves gives 1 region, got " + std::to_string(n));
}

int main()
{
  // the point counts are the smallest that the bounds need (the sanitized CI
  // run is the budget): the noisy cube, the cylinder and the smooth shapes
  // hold with 12000, 16000 and 8000 points
  test_cube(24000, 0., 0.01, 0.005);
  test_cube(12000, 0.003, 0.04, 0.035);
  test_two_planes(90.);
  test_two_planes(135.);
  test_cylinder();
  test_smooth("sphere", [](double, double, double) { return 1.; });
  test_smooth("smooth blob", [](double x, double y, double z) { return 1. + 0.15 * std::sin(2 * x) * std::cos(3 * y) + 0.1 * z * z; });
  return report();
}
