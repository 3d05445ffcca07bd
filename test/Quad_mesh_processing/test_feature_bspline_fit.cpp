// SPDX-License-Identifier: GPL-3.0-or-later
//
// Cubic B-spline least-squares fitting with knot insertion (seed 3.2.5).

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Quad_mesh_processing/fit_bspline_curve.h>

#include <algorithm>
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

static Point cubic(double u)
{
  return Point(1 + 2 * u - 3 * u * u + 4 * u * u * u, -0.5 + u * u - 2 * u * u * u, 0.25 * u + 0.5 * u * u * u);
}

int main()
{
  // 1. a sampled cubic polynomial is reproduced exactly, with one span
  {
    std::mt19937 gen(3);
    std::vector<Point> pts;
    std::vector<double> u;
    // evenly spaced parameters (so the data average is unbiased), in random order
    for(int i = 0; i <= 1000; ++i) u.push_back(i / 1000.);
    std::shuffle(u.begin(), u.end(), gen);
    for(double t : u) pts.push_back(cubic(t));
    // the tolerance is above the smoothing bias of the data average (falloff^2 |c''| / 4)
    QMP::Bspline_curve_3<K> c = QMP::fit_cubic_bspline_curve<K>(pts, u, 0.01, 0.01);
    double err = 0;
    for(int i = 0; i <= 1000; ++i)
      err = (std::max)(err, std::sqrt(CGAL::squared_distance(c(i / 1000.), cubic(i / 1000.))));
    expect(err < 1e-9, "sampled cubic reproduced exactly, max error " + std::to_string(err));
    expect(c.knots().size() == 8, "no knot inserted for a cubic, knots: " + std::to_string(c.knots().size()));
    // Bezier control points of the cubic: P0 = c(0), P1 = c(0) + c'(0)/3, ...
    Point p1(1 + 2. / 3, -0.5, 0.25 / 3);
    expect(std::sqrt(CGAL::squared_distance(c.control_points()[1], p1)) < 1e-9, "second control point is the Bezier point");
  }
  // 2. a helix needs knots; the insertion stops within tolerance
  {
    std::vector<Point> pts;
    std::vector<double> u;
    for(int i = 0; i <= 2000; ++i)
    {
      double t = i / 2000.;
      u.push_back(t);
      pts.push_back(Point(std::cos(6 * M_PI * t), std::sin(6 * M_PI * t), t));
    }
    const double tol = 1e-3;
    QMP::Bspline_curve_3<K> c = QMP::fit_cubic_bspline_curve<K>(pts, u, tol, 0.002);
    double err = 0;
    for(std::size_t i = 0; i < pts.size(); ++i)
      err = (std::max)(err, std::sqrt(CGAL::squared_distance(c(u[i]), pts[i])));
    expect(c.knots().size() > 12, "helix: knots were inserted, knots: " + std::to_string(c.knots().size()));
    // the tolerance is checked between nodal values only, so the error elsewhere may exceed it a little
    expect(err < 4 * tol, "helix: max error " + std::to_string(err) + " < 4 x tolerance");
    bool sorted = true;
    for(std::size_t i = 1; i < c.knots().size(); ++i) sorted = sorted && c.knots()[i - 1] <= c.knots()[i];
    expect(sorted && c.knots().front() == 0 && c.knots().back() == 1, "knot vector is clamped and non-decreasing");
    expect(c.control_points().size() + 4 == c.knots().size(), "control points = knots - 4");
  }
  // 3. noisy samples of a straight segment: ends interpolated, interior averaged
  {
    std::mt19937 gen(9);
    std::normal_distribution<double> N(0, 0.01);
    std::vector<Point> pts;
    std::vector<double> u;
    for(int i = 0; i <= 500; ++i)
    {
      double t = i / 500.;
      u.push_back(t);
      pts.push_back(Point(t + (i % 500 ? N(gen) : 0), (i % 500 ? N(gen) : 0), 0));
    }
    QMP::Bspline_curve_3<K> c = QMP::fit_cubic_bspline_curve<K>(pts, u, 0.05, 0.05);
    expect(c(0) == pts.front() && c(1) == pts.back(), "end points are interpolated");
    expect(std::abs(c(0.5).y()) < 0.01, "noise is averaged out at the middle, y = " + std::to_string(c(0.5).y()));
  }
  // 4. bad input
  {
    std::vector<Point> one(1, Point(0, 0, 0));
    std::vector<double> u1(1, 0.);
    bool thrown = false;
    try { QMP::fit_cubic_bspline_curve<K>(one, u1, 0.1, 0.1); } catch(const QMP::Bad_input_error&) { thrown = true; }
    expect(thrown, "one point: Bad_input_error");
    std::vector<Point> two = {Point(0, 0, 0), Point(std::numeric_limits<double>::quiet_NaN(), 0, 0)};
    std::vector<double> u2 = {0., 1.};
    thrown = false;
    try { QMP::fit_cubic_bspline_curve<K>(two, u2, 0.1, 0.1); } catch(const QMP::Bad_input_error&) { thrown = true; }
    expect(thrown, "NaN point: Bad_input_error");
    thrown = false;
    try { QMP::fit_cubic_bspline_curve<K>(two, u1, 0.1, 0.1); } catch(const QMP::Bad_input_error&) { thrown = true; }
    expect(thrown, "size mismatch: Bad_input_error");
    // two points only: the straight segment
    std::vector<Point> seg = {Point(0, 0, 0), Point(1, 2, 3)};
    QMP::Bspline_curve_3<K> c = QMP::fit_cubic_bspline_curve<K>(seg, u2, 0.1, 0.1);
    expect(std::sqrt(CGAL::squared_distance(c(0.5), Point(0.5, 1, 1.5))) < 1e-6, "two points give the segment");
  }
  if(failures) { std::cerr << failures << " check(s) failed" << std::endl; return EXIT_FAILURE; }
  std::cout << "all checks passed" << std::endl;
  return EXIT_SUCCESS;
}
