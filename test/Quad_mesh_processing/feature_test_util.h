// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Shared helpers of the feature curve tests (test_feature_curves_shapes,
// test_feature_noise): checks that count failures, a seeded sampler with
// uniform noise in a ball, the unit cube (points, edges, corners) and the
// comparison of two extraction results. Everything is in namespace
// qmp_feature_test; the header is included at global scope by the unity
// test driver, so it holds no `static` or global state outside that
// namespace.

#ifndef QMP_FEATURE_TEST_UTIL_H
#define QMP_FEATURE_TEST_UTIL_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Quad_mesh_processing/extract_feature_curves.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

namespace qmp_feature_test {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef std::vector<Point> Polyline;

/// the number of failed checks of the running test program
inline int& failures()
{
  static int n = 0;
  return n;
}

/// prints "ok: what" or "FAILED: what" (and counts the failure)
inline void expect(bool ok, const std::string& what)
{
  if(!ok) { ++failures(); std::cerr << "FAILED: " << what << std::endl; }
  else std::cout << "ok: " << what << std::endl;
}

inline std::string str(double v) { return std::to_string(v); }

/// the exit status of a test program: prints the summary
inline int report()
{
  if(failures()) { std::cerr << failures() << " check(s) failed" << std::endl; return EXIT_FAILURE; }
  std::cout << "all checks passed" << std::endl;
  return EXIT_SUCCESS;
}

/// uniform random numbers in [0, 1) from a fixed seed, and points moved by
/// noise uniform in a ball of radius `noise` (none when `noise <= 0`)
struct Sampler
{
  std::mt19937 gen;
  std::uniform_real_distribution<double> u{0., 1.};
  double noise;
  Sampler(unsigned seed, double noise_) : gen(seed), noise(noise_) {}
  double operator()() { return u(gen); }
  Point jitter(double x, double y, double z)
  {
    if(noise <= 0) return Point(x, y, z);
    double a, b, c;
    do { a = 2 * u(gen) - 1; b = 2 * u(gen) - 1; c = 2 * u(gen) - 1; } while(a * a + b * b + c * c > 1);
    return Point(x + noise * a, y + noise * b, z + noise * c);
  }
};

/// n points uniformly on the faces of the unit cube [0, 1]^3, with noise
inline std::vector<Point> cube_points(std::size_t n, double noise, unsigned seed)
{
  Sampler s(seed, noise);
  std::vector<Point> pts;
  pts.reserve(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    int f = int(s() * 6) % 6;
    double c[3];
    c[f / 2] = double(f % 2);
    c[(f / 2 + 1) % 3] = s();
    c[(f / 2 + 2) % 3] = s();
    pts.push_back(s.jitter(c[0], c[1], c[2]));
  }
  return pts;
}

/// the 12 edges of the unit cube; its 8 corners are appended to `corners`
inline std::vector<Polyline> cube_edges(std::vector<Point>& corners)
{
  std::vector<Polyline> edges;
  for(int a = 0; a < 3; ++a)
    for(int i = 0; i < 2; ++i)
      for(int j = 0; j < 2; ++j)
      {
        double p[3], q[3];
        p[a] = 0; q[a] = 1;
        p[(a + 1) % 3] = q[(a + 1) % 3] = i;
        p[(a + 2) % 3] = q[(a + 2) % 3] = j;
        edges.push_back({Point(p[0], p[1], p[2]), Point(q[0], q[1], q[2])});
      }
  for(int c = 0; c < 8; ++c) corners.push_back(Point(c & 1, (c >> 1) & 1, (c >> 2) & 1));
  return edges;
}

/// n points on two unit squares meeting at `angle_deg` along the x axis
/// (half of them on the square of the xy plane), with noise
inline std::vector<Point> two_planes_points(std::size_t n, double angle_deg, double noise, unsigned seed)
{
  const double t = angle_deg * 3.14159265358979323846 / 180.;
  Sampler s(seed, noise);
  std::vector<Point> pts;
  pts.reserve(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    double x = s(), v = s();
    pts.push_back(s() < 0.5 ? s.jitter(x, v, 0) : s.jitter(x, v * std::cos(t), v * std::sin(t)));
  }
  return pts;
}

/// n points on two unit half-planes at 90 degrees (y = 0 and z = 0, x in [0, 1]) joined by a
/// fillet of radius r along the x axis (the arc of centre (y, z) = (r, r)), uniformly by area,
/// with noise; r = 0 is the sharp edge along the x axis
inline std::vector<Point> fillet_points(std::size_t n, double r, double noise, unsigned seed)
{
  Sampler s(seed, noise);
  std::vector<Point> pts;
  pts.reserve(n);
  const double flat = 1. - r, L = 2. * flat + 1.5707963267948966 * r;
  for(std::size_t i = 0; i < n; ++i)
  {
    const double x = s(), u = s() * L;
    if(u < flat) pts.push_back(s.jitter(x, r + u, 0.));
    else if(u < 2. * flat) pts.push_back(s.jitter(x, 0., r + u - flat));
    else
    {
      const double phi = (u - 2. * flat) / r;
      pts.push_back(s.jitter(x, r - r * std::sin(phi), r - r * std::cos(phi)));
    }
  }
  return pts;
}

/// all curves of `r` sampled at most `step` apart, as one point set
inline std::vector<Point> all_samples(const CGAL::Quad_mesh_processing::Feature_curves_3<K>& r, double step)
{
  std::vector<Point> out;
  for(const Polyline& pl : r.sampled_curves(step)) out.insert(out.end(), pl.begin(), pl.end());
  return out;
}

/// the largest distance of a true corner to its nearest found corner
inline double max_corner_error(const std::vector<Point>& found, const std::vector<Point>& truth)
{
  double worst = 0;
  for(const Point& t : truth)
  {
    double best = 1e300;
    for(const Point& f : found) best = (std::min)(best, std::sqrt(CGAL::squared_distance(t, f)));
    worst = (std::max)(worst, best);
  }
  return worst;
}

/// `true` when two results hold bit for bit the same curves and counts
inline bool same_result(const CGAL::Quad_mesh_processing::Feature_curves_3<K>& a,
                        const CGAL::Quad_mesh_processing::Feature_curves_3<K>& b)
{
  if(a.curves.size() != b.curves.size() || a.corners != b.corners || a.noise_scale != b.noise_scale ||
     a.edge_points != b.edge_points || a.candidates != b.candidates)
    return false;
  for(std::size_t i = 0; i < a.curves.size(); ++i)
    if(a.curves[i].knots() != b.curves[i].knots() || a.curves[i].control_points() != b.curves[i].control_points())
      return false;
  return true;
}

} // namespace qmp_feature_test

#endif // QMP_FEATURE_TEST_UTIL_H
