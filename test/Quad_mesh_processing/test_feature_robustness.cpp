// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature curves: bad input gives a clear error or an empty result, and the
// parallel run gives exactly the sequential result.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Quad_mesh_processing/extract_feature_curves.h>
#include <CGAL/Quad_mesh_processing/feature_aligned_segmentation.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
namespace QMP = CGAL::Quad_mesh_processing;

static int failures = 0;
static void expect(bool ok, const std::string& what)
{
  if(!ok) { ++failures; std::cerr << "FAILED: " << what << std::endl; }
  else std::cout << "ok: " << what << std::endl;
}

template <class F>
static void expect_error(const std::string& what, QMP::Bad_input_error::Reason reason, F f)
{
  try { f(); }
  catch(const QMP::Bad_input_error& e)
  {
    expect(e.reason() == reason, what + ": Bad_input_error (" + e.what() + ")");
    return;
  }
  catch(const std::exception& e) { expect(false, what + ": unexpected exception " + e.what()); return; }
  expect(false, what + ": no error reported");
}

static std::vector<Point> noisy_cube(std::size_t n, double noise, unsigned seed)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> U(0, 1);
  std::vector<Point> pts;
  for(std::size_t i = 0; i < n; ++i)
  {
    int f = int(U(gen) * 6) % 6;
    double c[3];
    c[f / 2] = double(f % 2);
    c[(f / 2 + 1) % 3] = U(gen);
    c[(f / 2 + 2) % 3] = U(gen);
    pts.push_back(Point(c[0] + noise * (2 * U(gen) - 1), c[1] + noise * (2 * U(gen) - 1), c[2] + noise * (2 * U(gen) - 1)));
  }
  return pts;
}

int main()
{
  // ---- bad input
  expect_error("empty input", QMP::Bad_input_error::EMPTY, [] { QMP::extract_feature_curves(std::vector<Point>()); });
  expect_error("5 points", QMP::Bad_input_error::EMPTY, [] {
    std::vector<Point> p = {Point(0, 0, 0), Point(1, 0, 0), Point(0, 1, 0), Point(0, 0, 1), Point(1, 1, 1)};
    QMP::extract_feature_curves(p);
  });
  expect_error("a NaN coordinate", QMP::Bad_input_error::NON_FINITE, [] {
    std::vector<Point> p = noisy_cube(2000, 0, 1);
    p[17] = Point(0, std::numeric_limits<double>::quiet_NaN(), 0);
    QMP::extract_feature_curves(p);
  });
  expect_error("all points identical", QMP::Bad_input_error::DEGENERATE, [] {
    QMP::extract_feature_curves(std::vector<Point>(500, Point(1, 2, 3)));
  });
  expect_error("negative radius", QMP::Bad_input_error::DEGENERATE, [] {
    QMP::extract_feature_curves(noisy_cube(2000, 0, 1), QMP::parameters::rmls_radius(-1.));
  });
  {
    // a flat plane: no feature
    std::mt19937 gen(4);
    std::uniform_real_distribution<double> U(0, 1);
    std::vector<Point> p;
    for(int i = 0; i < 5000; ++i) p.push_back(Point(U(gen), U(gen), 0));
    QMP::Feature_curves_3<K> r = QMP::extract_feature_curves(p);
    expect(r.curves.empty(), "flat plane: no curve, got " + std::to_string(r.curves.size()));
    // a noisy plane: no feature either
    for(Point& q : p) q = Point(q.x(), q.y(), 0.002 * (2 * U(gen) - 1));
    r = QMP::extract_feature_curves(p);
    expect(r.curves.empty(), "noisy plane: no curve, got " + std::to_string(r.curves.size()));
  }
  {
    // collinear points, and points fewer than a neighbourhood (sparse)
    std::vector<Point> line;
    for(int i = 0; i < 100; ++i) line.push_back(Point(i * 0.01, 0, 0));
    QMP::Feature_curves_3<K> r = QMP::extract_feature_curves(line);
    expect(r.curves.empty(), "collinear points: no curve, got " + std::to_string(r.curves.size()));
    std::vector<Point> few = noisy_cube(12, 0, 3);
    r = QMP::extract_feature_curves(few);
    expect(r.curves.size() <= 12, "12 points: runs, " + std::to_string(r.curves.size()) + " curves");
    std::vector<std::size_t> region;
    std::size_t n = QMP::segment_along_feature_curves(std::vector<Point>(), r.sampled_curves(0.1), region);
    expect(n == 0 && region.empty(), "segmentation of an empty set: 0 regions");
  }
  {
    // the callback can stop the extraction
    QMP::Feature_curves_3<K> r = QMP::extract_feature_curves(
      noisy_cube(3000, 0, 1), CGAL::parameters::callback([](double) { return false; }));
    expect(r.cancelled && r.curves.empty(), "callback returning false cancels");
  }

  // ---- parallel == sequential, bit for bit
  {
    std::vector<Point> p = noisy_cube(15000, 0.004, 21);
    QMP::Feature_curves_3<K> s = QMP::extract_feature_curves<CGAL::Sequential_tag>(p, CGAL::parameters::random_seed(5));
    QMP::Feature_curves_3<K> q = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(p, CGAL::parameters::random_seed(5));
    bool same = s.curves.size() == q.curves.size() && s.corners == q.corners && s.candidates == q.candidates &&
                s.edge_points == q.edge_points && s.upsampled == q.upsampled && s.tau == q.tau;
    for(std::size_t i = 0; same && i < s.curves.size(); ++i)
      same = s.curves[i].knots() == q.curves[i].knots() && s.curves[i].control_points() == q.curves[i].control_points() &&
             s.polylines[i] == q.polylines[i];
    expect(same, "parallel and sequential results are identical (" + std::to_string(s.curves.size()) + " curves)");
    expect(s.curves.size() >= 12, "noisy cube: at least 12 curves, got " + std::to_string(s.curves.size()));
    std::vector<std::size_t> rs, rq;
    std::size_t ns = QMP::segment_along_feature_curves<CGAL::Sequential_tag>(p, s.sampled_curves(0.01), rs);
    std::size_t nq = QMP::segment_along_feature_curves<CGAL::Parallel_if_available_tag>(p, s.sampled_curves(0.01), rq);
    expect(ns == nq && rs == rq, "parallel and sequential segmentations are identical (" + std::to_string(ns) + " regions)");
#ifdef CGAL_LINKED_WITH_TBB
    std::cout << "(parallel run used TBB)" << std::endl;
#else
    std::cout << "(TBB not available: the parallel tag ran sequentially)" << std::endl;
#endif
  }
  if(failures) { std::cerr << failures << " check(s) failed" << std::endl; return EXIT_FAILURE; }
  std::cout << "all checks passed" << std::endl;
  return EXIT_SUCCESS;
}
