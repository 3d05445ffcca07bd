// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature curves from noisy analytic point sets: two planes at 90 degrees and
// a cube, with uniform noise in a ball of radius 0.01 d_B (d_B the diagonal
// of the bounding box). The noise is estimated from the data and the
// defaults adapt to it; exact curve counts and distance bounds keep the
// noisy path from silently regressing. Parallel and sequential runs agree.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Quad_mesh_processing/extract_feature_curves.h>
#include <CGAL/Quad_mesh_processing/feature_curve_accuracy.h>

#include <cmath>
#include <cstdlib>
#include <iostream>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef std::vector<Point> Polyline;
namespace QMP = CGAL::Quad_mesh_processing;

static int failures = 0;
static void expect(bool ok, const std::string& what)
{
  if(!ok) { ++failures; std::cerr << "FAILED: " << what << std::endl; }
  else std::cout << "ok: " << what << std::endl;
}
static std::string str(double v) { return std::to_string(v); }

struct Noisy_sampler
{
  std::mt19937 gen;
  std::uniform_real_distribution<double> u{0., 1.};
  double radius;
  Noisy_sampler(unsigned seed, double r) : gen(seed), radius(r) {}
  double operator()() { return u(gen); }
  // uniform in the ball of radius `radius`
  Point jitter(double x, double y, double z)
  {
    double a, b, c;
    do { a = 2 * u(gen) - 1; b = 2 * u(gen) - 1; c = 2 * u(gen) - 1; } while(a * a + b * b + c * c > 1);
    return Point(x + radius * a, y + radius * b, z + radius * c);
  }
};

static std::vector<Point> samples_of(const QMP::Feature_curves_3<K>& r, double step)
{
  std::vector<Point> out;
  for(const Polyline& pl : r.sampled_curves(step)) out.insert(out.end(), pl.begin(), pl.end());
  return out;
}

static bool same_result(const QMP::Feature_curves_3<K>& a, const QMP::Feature_curves_3<K>& b)
{
  if(a.curves.size() != b.curves.size() || a.corners != b.corners || a.noise_scale != b.noise_scale ||
     a.edge_points != b.edge_points || a.candidates != b.candidates)
    return false;
  for(std::size_t i = 0; i < a.curves.size(); ++i)
    if(a.curves[i].knots() != b.curves[i].knots() || a.curves[i].control_points() != b.curves[i].control_points())
      return false;
  return true;
}

// two unit squares meeting at 90 degrees along the x axis; d_B = sqrt(3)
static void test_two_planes_noisy()
{
  const double dB = std::sqrt(3.), l = 0.01 * dB;
  const std::string tag = "two planes at 90 degrees, uniform noise 0.01 d_B: ";
  Noisy_sampler s(21, l);
  std::vector<Point> pts;
  for(int i = 0; i < 16000; ++i)
  {
    double x = s(), v = s();
    pts.push_back(s() < 0.5 ? s.jitter(x, v, 0) : s.jitter(x, 0, v));
  }
  QMP::Feature_curves_3<K> r = QMP::extract_feature_curves(pts);
  // the normal component of noise uniform in a ball of radius l has sigma l / sqrt(5)
  expect(r.noise_scale > 0.3 * l && r.noise_scale < 0.8 * l,
         tag + "estimated noise in (0.3, 0.8) l, got " + str(r.noise_scale / l) + " l");
  expect(r.curves.size() == 1, tag + "1 curve, got " + std::to_string(r.curves.size()));
  std::vector<Polyline> truth = {{Point(0, 0, 0), Point(1, 0, 0)}};
  std::vector<Point> none;
  QMP::Feature_accuracy acc = QMP::feature_accuracy<K>(samples_of(r, 0.002), none, truth, none, dB);
  expect(acc.max < 0.02, tag + "max curve-to-crease distance < 0.02 d_B, got " + str(acc.max));
  expect(acc.mean < 0.004, tag + "mean curve-to-crease distance < 0.004 d_B, got " + str(acc.mean));
  expect(acc.coverage[1] > 0.85, tag + "coverage at 0.01 d_B > 0.85, got " + str(acc.coverage[1]));
}

static void test_cube_noisy()
{
  const double dB = std::sqrt(3.), l = 0.01 * dB;
  const std::string tag = "cube, uniform noise 0.01 d_B: ";
  Noisy_sampler s(7, l);
  std::vector<Point> pts;
  for(int i = 0; i < 24000; ++i)
  {
    int f = int(s() * 6) % 6;
    double c[3];
    c[f / 2] = double(f % 2);
    c[(f / 2 + 1) % 3] = s();
    c[(f / 2 + 2) % 3] = s();
    pts.push_back(s.jitter(c[0], c[1], c[2]));
  }
  QMP::Feature_curves_3<K> r = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts);
  expect(r.curves.size() == 12, tag + "12 curves, got " + std::to_string(r.curves.size()));
  std::vector<Polyline> truth;
  std::vector<Point> truth_corners;
  for(int a = 0; a < 3; ++a)
    for(int i = 0; i < 2; ++i)
      for(int j = 0; j < 2; ++j)
      {
        double p[3], q[3];
        p[a] = 0; q[a] = 1;
        p[(a + 1) % 3] = q[(a + 1) % 3] = i;
        p[(a + 2) % 3] = q[(a + 2) % 3] = j;
        truth.push_back({Point(p[0], p[1], p[2]), Point(q[0], q[1], q[2])});
      }
  for(int c = 0; c < 8; ++c) truth_corners.push_back(Point(c & 1, (c >> 1) & 1, (c >> 2) & 1));
  QMP::Feature_accuracy acc = QMP::feature_accuracy<K>(samples_of(r, 0.002), r.corners, truth, truth_corners, dB);
  expect(r.corners.size() == 8, tag + "8 corners, got " + std::to_string(r.corners.size()));
  expect(acc.max < 0.03, tag + "max curve-to-edge distance < 0.03 d_B, got " + str(acc.max));
  expect(acc.coverage[1] > 0.9, tag + "coverage at 0.01 d_B > 0.9, got " + str(acc.coverage[1]));
  expect(acc.precision[1] > 0.95, tag + "precision at 0.01 d_B > 0.95, got " + str(acc.precision[1]));
  std::cout << tag << "mean " << acc.mean << " max " << acc.max << " corners " << r.corners.size() << " P/R "
            << acc.corner_precision << "/" << acc.corner_recall << std::endl;
  QMP::Feature_curves_3<K> seq = QMP::extract_feature_curves<CGAL::Sequential_tag>(pts);
  expect(same_result(r, seq), tag + "parallel and sequential runs give identical curves");
}

int main()
{
  test_two_planes_noisy();
  test_cube_noisy();
  if(failures) { std::cerr << failures << " check(s) failed" << std::endl; return EXIT_FAILURE; }
  std::cout << "all checks passed" << std::endl;
  return EXIT_SUCCESS;
}
