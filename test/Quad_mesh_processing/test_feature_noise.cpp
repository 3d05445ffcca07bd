// SPDX-License-Identifier: GPL-3.0-or-later
//
// Feature curves from noisy analytic point sets: two planes at 90 degrees (and
// at 90 and 135 degrees with noise 0.02 d_B, for the refit of the edge surfaces) and
// a cube, with uniform noise in a ball of radius 0.01 d_B (d_B the diagonal
// of the bounding box). The noise is estimated from the data and the
// defaults adapt to it; exact curve counts and distance bounds keep the
// noisy path from silently regressing. Parallel and sequential runs agree.
// A shallow edge of 40 degrees is found by the fold test of single-surface neighbourhoods, also
// below the residual threshold (bending candidates); a rounded edge gives no curve.
// A clean but coarse sample (a cube of 6000 points, where most
// neighbourhoods hold an edge) is not mistaken for a noisy one.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Quad_mesh_processing/extract_feature_curves.h>
#include <CGAL/Quad_mesh_processing/feature_curve_accuracy.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Denoise.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Rmls.h>
#include "feature_test_util.h"

#include <algorithm>
#include <memory>
#include <random>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <iostream>
#include <string>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_feature_test;

// two unit squares meeting at 90 degrees along the x axis; d_B = sqrt(3)

// the accuracy of the curves of r against the crease of two_planes_points() (the x axis, no corner)
static QMP::Feature_accuracy crease_accuracy(const QMP::Feature_curves_3<K>& r, double dB)
{
  const std::vector<Polyline> truth = {{Point(0, 0, 0), Point(1, 0, 0)}};
  const std::vector<Point> none;
  return QMP::feature_accuracy<K>(all_samples(r, 0.002), none, truth, none, dB);
}

// mean, max and coverage@0.01 of acc below the bounds (printed)
static void expect_crease(const QMP::Feature_accuracy& acc, const std::string& tag, double mean, double max,
                          double coverage)
{
  std::cout << tag << "mean " << acc.mean << " max " << acc.max << " coverage@0.01 " << acc.coverage[1] << std::endl;
  expect(acc.mean < mean, tag + "mean curve-to-crease distance < " + str(mean) + " d_B, got " + str(acc.mean));
  expect(acc.max < max, tag + "max curve-to-crease distance < " + str(max) + " d_B, got " + str(acc.max));
  expect(acc.coverage[1] > coverage, tag + "coverage at 0.01 d_B > " + str(coverage) + ", got " + str(acc.coverage[1]));
}
static void test_two_planes_noisy()
{
  const double dB = std::sqrt(3.), l = 0.01 * dB;
  const std::string tag = "two planes at 90 degrees, uniform noise 0.01 d_B: ";
  std::vector<Point> pts = two_planes_points(16000, 90., l, 21);
  QMP::Feature_curves_3<K> r = QMP::extract_feature_curves(pts);
  // the normal component of noise uniform in a ball of radius l has sigma l / sqrt(5)
  expect(r.noise_scale > 0.3 * l && r.noise_scale < 0.8 * l,
         tag + "estimated noise in (0.3, 0.8) l, got " + str(r.noise_scale / l) + " l");
  expect(r.curves.size() == 1, tag + "1 curve, got " + std::to_string(r.curves.size()));
  expect_crease(crease_accuracy(r, dB), tag, 0.004, 0.02, 0.85);
  // the noisy path is deterministic too (the cube below runs in parallel only)
  QMP::Feature_curves_3<K> par = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts);
  expect(same_result(r, par), tag + "parallel and sequential runs give identical curves");
}

static void test_cube_noisy()
{
  const double dB = std::sqrt(3.), l = 0.01 * dB;
  const std::string tag = "cube, uniform noise 0.01 d_B: ";
  std::vector<Point> pts = cube_points(24000, l, 7);
  QMP::Feature_curves_3<K> r = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts);
  expect(r.curves.size() == 12, tag + "12 curves, got " + std::to_string(r.curves.size()));
  std::vector<Point> truth_corners;
  std::vector<Polyline> truth = cube_edges(truth_corners);
  QMP::Feature_accuracy acc = QMP::feature_accuracy<K>(all_samples(r, 0.002), r.corners, truth, truth_corners, dB);
  expect(r.corners.size() == 8, tag + "8 corners, got " + std::to_string(r.corners.size()));
  expect(acc.max < 0.03, tag + "max curve-to-edge distance < 0.03 d_B, got " + str(acc.max));
  expect(acc.coverage[1] > 0.9, tag + "coverage at 0.01 d_B > 0.9, got " + str(acc.coverage[1]));
  expect(acc.precision[1] > 0.95, tag + "precision at 0.01 d_B > 0.95, got " + str(acc.precision[1]));
  std::cout << tag << "mean " << acc.mean << " max " << acc.max << " corners " << r.corners.size() << " P/R "
            << acc.corner_precision << "/" << acc.corner_recall << std::endl;
}

// The two surfaces of an edge projection are refit on the points of their side of the edge
// line (Rmls_engine::refine_pair()). Two planes at 90 and at 135 degrees with noise 0.02 d_B,
// six samples each, mean and max curve-to-crease distance. The bounds hold for the average of
// the means, the worst max and the median max: a single sample's max depends on the noise near
// the ends of the crease (at 135 degrees, one refit with planes gave maxima from 0.0095 to
// 0.0496 d_B over these six seeds). Measured (average mean / median max / worst max, d_B):
// - the refit on the unambiguous points (by their residuals): 0.0062, 0.0050, 0.0068 and
//   0.0102, 0.0100, 0.0089 means on the first three seeds;
// - one refit with planes, at 135 degrees: 0.0050 / 0.0162 / 0.0496;
// - two refits, quadrics by F test, gap of one sigma (the default): 0.0045 / 0.0144 / 0.0276 at
//   135 degrees, 0.0023 / 0.0090 / 0.0122 at 90 degrees.
static void test_two_planes_refit()
{
  const double dB = std::sqrt(3.), l = 0.02 * dB;
  for(double angle : { 90., 135. })
  {
    const std::string tag = "two planes at " + std::to_string(int(angle)) + " degrees, uniform noise 0.02 d_B: ";
    double sum = 0.;
    std::vector<double> maxima;
    for(unsigned seed : { 21u, 22u, 23u, 24u, 25u, 26u })
    {
      std::vector<Point> pts = two_planes_points(16000, angle, l, seed);
      QMP::Feature_curves_3<K> r = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts);
      expect(r.curves.size() == 1, tag + "1 curve, got " + std::to_string(r.curves.size()));
      const QMP::Feature_accuracy acc = crease_accuracy(r, dB);
      std::cout << tag << "seed " << seed << ": mean " << acc.mean << " max " << acc.max << " coverage@0.01 "
                << acc.coverage[1] << std::endl;
      sum += acc.mean;
      maxima.push_back(acc.max);
    }
    std::sort(maxima.begin(), maxima.end());
    const double median_max = 0.5 * (maxima[2] + maxima[3]);
    const double bound = angle == 90. ? 0.0040 : 0.0055;
    expect(sum / 6. < bound, tag + "average mean distance < " + str(bound) + " d_B, got " + str(sum / 6.));
    expect(median_max < 0.02, tag + "median max curve-to-crease distance < 0.02 d_B, got " + str(median_max));
    expect(maxima.back() < 0.035, tag + "worst max curve-to-crease distance < 0.035 d_B, got " + str(maxima.back()));
  }
}

// The refit by side of Rmls_engine::refine_pair() on its own: Newton projections of points near
// the crease of two half-planes at 90 degrees (noise uniform in a ball of radius 0.02 d_B, 40000
// points, R = 8 sigma holds about 1000 of them), with the engine options of the noisy mode.
// The refit of the session of 2026-12-22 (two refits, up to 4 x max_neighbors points, no points
// within one sigma of the line, quadrics by F test) against the single refit before it, on the
// same sample: the median distance of the projections to the crease. Measured 0.0066 -> 0.0033
// d_B (a denser wedge, 2000 points in the ball and three refits: 0.0048 -> 0.0012).
static void test_refit_by_side()
{
  namespace FC = QMP::internal::Feature_curves;
  const std::string tag = "refit by side, two noisy half-planes at 90 degrees: ";
  const double dB = std::sqrt(3.), l = 0.02 * dB, sigma = l / std::sqrt(5.);
  std::vector<Point> pts = two_planes_points(40000, 90., l, 31);
  FC::Rmls_options o;
  o.radius = 8. * sigma;
  o.noise = sigma;
  o.degree = 1;
  o.kappa = 2.;
  o.refine = true;
  o.skip_parallel = true;
  o.wedges = false;
  o.min_refit_angle_deg = 20.;
  FC::Rmls_options single = o;
  o.refine_iterations = 2;
  o.refine_degree = 2;
  o.refine_f_test = 4.;
  o.refine_neighbors = 4 * o.max_neighbors;
  o.refine_gap = 1.;
  double median[2] = {0., 0.};
  for(int variant = 0; variant < 2; ++variant)
  {
    FC::Rmls_engine<K> engine(pts, variant == 0 ? single : o);
    const std::vector<FC::Vec3>& P = engine.points();
    std::vector<double> err;
    for(std::size_t i = 0; i < P.size(); i += 3)
    {
      const FC::Vec3& p = P[i];
      if(p.x() < 0.25 || p.x() > 0.75 || std::hypot(p.y(), p.z()) > 0.5 * o.radius) continue;
      std::vector<std::size_t> ball;
      std::vector<FC::Local_surface> sf = engine.surfaces(p, i, 1., &ball);
      FC::Vec3 e;
      if(engine.project_to_edge(p, sf, e, &ball)) err.push_back(std::hypot(e.y(), e.z()) / dB);
    }
    expect(err.size() > 200, tag + "more than 200 projections, got " + std::to_string(err.size()));
    if(err.empty()) return;
    std::nth_element(err.begin(), err.begin() + std::ptrdiff_t(err.size() / 2), err.end());
    median[variant] = err[err.size() / 2];
    std::cout << tag << (variant == 0 ? "single refit" : "default refit") << ": " << err.size()
              << " projections, median distance " << median[variant] << " d_B" << std::endl;
  }
  expect(median[1] < 0.6 * median[0] && median[1] < 0.0045,
         tag + "median distance below 0.6 times the single refit's and below 0.0045 d_B, got " + str(median[0]) +
           " -> " + str(median[1]) + " d_B");
}

// Balls of radius R holding many times max_neighbors points are gathered from a kd-tree on a
// fixed subset of the points (Rmls_engine::prepare_sparse_search()): exactly max_neighbors
// points of the ball, in increasing index order; smaller balls and sparse clouds use the full
// tree, and its results are the thinned ball itself.
static void test_sparse_search()
{
  namespace FC = QMP::internal::Feature_curves;
  const std::string tag = "sparse ball search: ";
  std::vector<Point> pts = two_planes_points(80000, 90., 0.01, 5);
  FC::Rmls_options o;
  o.radius = 0.15;   // up to 2800 points per ball
  FC::Rmls_engine<K> engine(pts, o);
  const std::size_t m = engine.sparse_search_size();
  expect(m > 0 && m < 0.6 * double(pts.size()),
         tag + "a subset of at most about half the points, got " + std::to_string(m) + " of " + std::to_string(pts.size()));
  const double r2 = o.radius * o.radius;
  for(std::size_t q = 0; q < pts.size(); q += 997)
  {
    const FC::Vec3 x(pts[q].x(), pts[q].y(), pts[q].z());
    std::vector<std::size_t> nb, full;
    engine.neighbors(x, o.radius, nb);
    engine.search().in_ball(pts[q], o.radius, full);
    expect(nb.size() == (std::min)(o.max_neighbors, full.size()),
           tag + "min(max_neighbors, ball) points, got " + std::to_string(nb.size()) + " of " + std::to_string(full.size()));
    bool sorted = true, inside = true;
    for(std::size_t k = 0; k < nb.size(); ++k)
    {
      if(k > 0 && !(nb[k - 1] < nb[k])) sorted = false;
      if(CGAL::squared_distance(pts[nb[k]], pts[q]) > r2) inside = false;
    }
    expect(sorted && inside, tag + "increasing indices of points within R");
    // below R: the full tree, thinned
    engine.neighbors(x, 0.5 * o.radius, nb);
    engine.search().in_ball(pts[q], 0.5 * o.radius, full);
    engine.thin(full);
    expect(nb == full, tag + "balls below R are the full ball, thinned");
  }
  o.radius = 0.02;   // about 80 points per ball
  engine.set_options(o);
  expect(engine.sparse_search_size() == 0, tag + "no sparse search for small balls");
}

// The extractor stores the points along a Hilbert curve and gives the engine their input
// indices as identifiers: an engine on a permuted copy with identifiers must list, thin and
// subsample every neighbourhood as the engine on the input order does, and so give bitwise the
// same residuals and RMLS surfaces (the sparse search, the radix sort by identifier of balls
// of 256 points and more, and the std::sort of smaller ones all run here).
static void test_identifiers()
{
  namespace FC = QMP::internal::Feature_curves;
  const std::string tag = "engine with identifiers: ";
  const std::vector<Point> pts = two_planes_points(40000, 90., 0.01, 7);
  const std::size_t n = pts.size();
  // a permutation: position p holds input point ids[p]
  std::vector<std::size_t> ids(n), pos(n);
  for(std::size_t i = 0; i < n; ++i) ids[i] = i;
  std::mt19937 g(11);
  std::shuffle(ids.begin(), ids.end(), g);
  std::vector<Point> permuted(n);
  for(std::size_t p = 0; p < n; ++p) { permuted[p] = pts[ids[p]]; pos[ids[p]] = p; }
  FC::Rmls_options o;
  o.radius = 0.1;          // about 630 points per ball
  o.max_neighbors = 64;    // thinned, with a sparse search of every second point
  o.noise = 0.004;
  FC::Rmls_engine<K> a(pts, o),
      b(permuted, o, std::make_shared<const std::vector<std::size_t>>(ids), std::make_shared<const std::vector<std::size_t>>(pos));
  expect(a.sparse_search_size() > 0 && a.sparse_search_size() == b.sparse_search_size(),
         tag + "the same sparse search, got " + std::to_string(a.sparse_search_size()) + " and " +
         std::to_string(b.sparse_search_size()));
  std::size_t differ = 0, checked = 0, sized = 0;
  for(std::size_t q = 0; q < n; q += 199)
  {
    const FC::Vec3 x(pts[q].x(), pts[q].y(), pts[q].z());
    for(double f : {0.25, 0.6, 1., 1.5})
    {
      std::vector<std::size_t> na, nb;
      a.neighbors(x, f * o.radius, na);
      b.neighbors(x, f * o.radius, nb);
      for(std::size_t& k : nb) k = b.id(k);
      if(na != nb) ++differ;
      if(na.size() > 1) ++sized;
      ++checked;
    }
    double bend_a = 0, bend_b = 0;
    if(a.residual(q, &bend_a) != b.residual(b.position(q), &bend_b) || bend_a != bend_b) ++differ;
    std::vector<std::size_t> ball_a, ball_b;
    const std::vector<FC::Local_surface> sa = a.surfaces(x, q, 1., &ball_a), sb = b.surfaces(x, q, 1., &ball_b);
    for(std::size_t& k : ball_b) k = b.id(k);
    bool same = sa.size() == sb.size() && ball_a == ball_b;
    for(std::size_t k = 0; same && k < sa.size(); ++k) same = sa[k].n == sb[k].n && std::equal(sa[k].c, sa[k].c + 6, sb[k].c);
    if(!same) ++differ;
  }
  expect(sized > checked / 2, tag + "non-trivial balls");
  expect(differ == 0, tag + "same neighbourhoods, residuals and surfaces, " + std::to_string(differ) + " differ");
  expect(b.id(b.position(123)) == 123 && a.id(5) == 5 && a.position(5) == 5, tag + "id() and position()");

  // the extractor's stage 1 reports input indices and residuals in the input order
  const std::vector<Point> small = two_planes_points(16000, 90., 0.01 * std::sqrt(3.), 21);
  QMP::Feature_curve_extractor<K, CGAL::Sequential_tag> x(small, QMP::parameters::denoising_iterations(0u));
  const std::vector<std::size_t> F = x.select_candidates();
  const double tau = x.result().tau;
  bool increasing = true, above = true;
  std::size_t high = 0;
  for(std::size_t k = 0; k < F.size(); ++k)
  {
    if(k > 0 && !(F[k - 1] < F[k])) increasing = false;
    if(!(x.residuals()[F[k]] > 0.)) above = false;
    if(x.residuals()[F[k]] > tau) ++high;
  }
  std::size_t over = 0;
  for(double r : x.residuals()) if(r > tau) ++over;
  expect(!F.empty() && increasing && above, tag + "stage 1: increasing input indices with a residual");
  expect(high == over && F.size() == over + x.result().bend_candidates,
         tag + "stage 1: the candidates are the input points above tau and the bending ones, got " +
         std::to_string(F.size()) + " for " + std::to_string(over) + " + " + std::to_string(x.result().bend_candidates));
}

// The noisy path on a cloud dense enough for the sparse search (two planes at 90 degrees,
// 80000 points, noise 0.02 d_B): one curve close to the crease, parallel = sequential.
static void test_two_planes_dense()
{
  const double dB = std::sqrt(3.), l = 0.02 * dB;
  const std::string tag = "two planes, 80000 points, uniform noise 0.02 d_B: ";
  std::vector<Point> pts = two_planes_points(80000, 90., l, 31);
  // the noisy path without the denoising, which this cloud would get by default (test_denoising())
  const auto np = QMP::parameters::denoising_iterations(0u);
  QMP::Feature_curves_3<K> par = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts, np);
  QMP::Feature_curves_3<K> seq = QMP::extract_feature_curves<CGAL::Sequential_tag>(pts, np);
  expect(par.denoising_radius == 0., tag + "not denoised with denoising_iterations(0)");
  {
    namespace FC = QMP::internal::Feature_curves;
    FC::Rmls_options o;
    o.radius = par.rmls_radius;
    expect(FC::Rmls_engine<K>(pts, o).sparse_search_size() > 0, tag + "the sparse search is used");
  }
  expect(par.curves.size() == 1, tag + "1 curve, got " + std::to_string(par.curves.size()));
  expect(same_result(par, seq), tag + "parallel and sequential runs give identical curves");
  expect_crease(crease_accuracy(par, dB), tag, 0.004, 0.02, 0.95);
}

// The stride of stages 1 and 2 (candidate_stride): the noisy two planes of
// test_two_planes_dense() (dense enough for the sparse search, below the 250000 points of the
// other rule) get the sparse search's stride, at least 2: residuals and candidates only on every
// k-th point, the others residual 0; with candidate_stride(1) every point is visited, and both
// are as accurate. Noise-free input keeps stride 1 whatever is asked.
static void test_candidate_stride()
{
  const double dB = std::sqrt(3.), l = 0.02 * dB;
  const std::string tag = "candidate stride, two planes, 80000 points, uniform noise 0.02 d_B: ";
  std::vector<Point> pts = two_planes_points(80000, 90., l, 31);
  const auto np = QMP::parameters::denoising_iterations(0u);
  QMP::Feature_curve_extractor<K, CGAL::Sequential_tag> x(pts, np);
  const std::vector<std::size_t> F = x.select_candidates();
  const std::size_t k = x.result().candidate_stride;
  std::cout << tag << "automatic stride " << k << ", " << F.size() << " candidates" << std::endl;
  expect(k >= 2, tag + "automatic stride at least 2, got " + std::to_string(k));
  bool on_stride = true;
  for(std::size_t i : F) on_stride = on_stride && i % k == 0;
  expect(on_stride, tag + "every candidate is a multiple of the stride");
  std::size_t off = 0, on = 0;
  for(std::size_t i = 0; i < x.residuals().size(); ++i)
  {
    if(i % k != 0 && x.residuals()[i] != 0.) ++off;
    if(i % k == 0 && x.residuals()[i] > 0.) ++on;
  }
  expect(off == 0, tag + "no residual off the stride, got " + std::to_string(off));
  expect(on > pts.size() / (2 * k), tag + "residuals on the stride, got " + std::to_string(on));

  QMP::Feature_curve_extractor<K, CGAL::Sequential_tag> z(pts, QMP::parameters::candidate_stride(0u, np));
  expect(z.result().candidate_stride == k, tag + "candidate_stride(0) is the automatic choice");

  // one run with every point (its stage 1 gives the candidate count too)
  QMP::Feature_curve_extractor<K, CGAL::Parallel_if_available_tag> y(pts, QMP::parameters::candidate_stride(1u, np));
  const QMP::Feature_curves_3<K> r_all = y.run();
  const std::size_t n_all = r_all.candidates;
  expect(r_all.candidate_stride == 1, tag + "candidate_stride(1): every point");
  expect(double(n_all) > 1.5 * double(F.size()),
         tag + "candidate_stride(1): more candidates, got " + std::to_string(n_all) + " against " + std::to_string(F.size()));
  expect(r_all.curves.size() == 1, tag + "candidate_stride(1): 1 curve, got " + std::to_string(r_all.curves.size()));
  expect_crease(crease_accuracy(r_all, dB), tag + "candidate_stride(1): ", 0.004, 0.02, 0.95);
  // the stride is set by the constructor: no run needed to see it
  QMP::Feature_curve_extractor<K, CGAL::Sequential_tag> x3(pts, QMP::parameters::candidate_stride(3u, np));
  expect(x3.result().candidate_stride == 3, tag + "candidate_stride(3) is used");

  const QMP::Feature_curves_3<K> clean = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(
    two_planes_points(20000, 90., 0., 32), QMP::parameters::candidate_stride(3u));
  expect(clean.candidate_stride == 1, "candidate stride, clean two planes: stride 1, got " + std::to_string(clean.candidate_stride));
  expect(clean.curves.size() == 1, "candidate stride, clean two planes: 1 curve, got " + std::to_string(clean.curves.size()));
}

// the residuals of 6-spacing neighbourhoods of a coarse sample are mostly
// from the edges: the noise estimate must see that they shrink with the radius
static void test_cube_coarse_clean()
{
  const std::string tag = "clean cube, 6000 points: ";
  std::vector<Point> pts = cube_points(6000, 0., 3);
  QMP::Feature_curves_3<K> r = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts);
  expect(r.noise_scale < 0.1 * r.average_spacing, tag + "estimated noise below 0.1 spacing (noise-free path), got " +
                                                     str(r.noise_scale / r.average_spacing) + " spacing");
  expect(r.rmls_radius <= 6 * r.average_spacing, tag + "default radius at most 6 spacings (not scaled to noise), got " +
                                                    str(r.rmls_radius / r.average_spacing));
  expect(r.curves.size() == 12, tag + "12 curves, got " + std::to_string(r.curves.size()));
  expect(r.corners.size() == 8, tag + "8 corners, got " + std::to_string(r.corners.size()));
  std::vector<Point> truth_corners;
  std::vector<Polyline> truth = cube_edges(truth_corners);
  const double dB = std::sqrt(3.);
  QMP::Feature_accuracy acc = QMP::feature_accuracy<K>(all_samples(r, 0.002), r.corners, truth, truth_corners, dB);
  expect(acc.max < 0.01, tag + "max curve-to-edge distance < 0.01 d_B, got " + str(acc.max));
  expect(acc.coverage[1] > 0.95, tag + "coverage at 0.01 d_B > 0.95, got " + str(acc.coverage[1]));
}

// The noise estimate does not depend on the density. Two planes at 90 degrees with noise uniform
// in a ball of radius l = 0.1 (the robust sigma of its normal component, 1.4826 times the median
// of |z|, is 0.5149 l): at 160000 points the balls of 6 spacings are too small for the noise
// (estimate over 6 spacings 0.43 of the radius) and the estimate there was 0.589 of the truth,
// against 0.799 at 40000 points. Raised radii bring both to 0.82 (measured). With the default
// denoising, the filter's balls hold about 4000 points at 160000 points and go through the sparse
// search (every 3rd point): the residual noise still drops below 0.7 of the input's (0.56 measured).
static void test_noise_estimate()
{
  const double l = 0.1, truth = 0.5149 * l;
  double estimate[2] = {0., 0.};
  const std::size_t sizes[2] = {40000, 160000};
  for(int k = 0; k < 2; ++k)
  {
    const std::string tag = "two planes, noise 0.1, " + std::to_string(sizes[k]) + " points: ";
    const std::vector<Point> pts = two_planes_points(sizes[k], 90., l, 7);
    QMP::Feature_curve_extractor<K> ex(pts, QMP::parameters::denoising_iterations(0));
    estimate[k] = ex.noise_scale();
    expect(estimate[k] > 0.75 * truth && estimate[k] < 1.05 * truth,
           tag + "estimated noise within (0.75, 1.05) of the robust sigma, got " + str(estimate[k] / truth));
#ifndef QMP_TEST_SANITIZED
    if(k == 1)
    {
      QMP::Feature_curve_extractor<K, CGAL::Parallel_if_available_tag> denoised(pts);
      const auto& r = denoised.result();
      expect(r.denoising_radius > 0. && r.residual_noise_scale < 0.7 * r.noise_scale,
             tag + "denoised by default, residual noise below 0.7 of the input's, got " +
                 str(r.residual_noise_scale / r.noise_scale));
    }
#endif
  }
  expect(std::abs(estimate[1] / estimate[0] - 1.) < 0.1,
         "two planes, noise 0.1: the estimates at 40000 and 160000 points within 10 %, got " +
             str(estimate[1] / estimate[0]));
}

// The feature-preserving denoising (denoising_iterations; automatic by default: one pass when the
// filter's balls hold at least 100 points). The filter alone: one pass lowers the offsets from the
// true planes (0.6 of them, measured), at the crease of two planes the points stay on their own
// side (offsets from the nearer true plane shrink there too), invalid options leave the points
// as they are. Free borders are found on squares, none on a closed cube. In the extraction: a
// sparse noisy cloud and a clean one are not denoised, a bad radius is refused, sparse squares
// denoised on request give no curve along their borders, and the dense noisy two planes are
// denoised by default and give one curve close to the crease, the same with both concurrency tags.
static void test_denoising()
{
  namespace FC = QMP::internal::Feature_curves;
  const double dB = std::sqrt(3.), l = 0.02 * dB, sigma = l / std::sqrt(5.);
  {
    const std::string tag = "bilateral denoising, two planes at 90 degrees, 40000 points, noise 0.02 d_B: ";
    std::vector<Point> pts = two_planes_points(40000, 90., l, 41);
    FC::Rmls_options o;
    o.radius = 3. * sigma;
    FC::Rmls_engine<K> engine(pts, o);
    std::vector<FC::Vec3> P = engine.points();
    // offset from the nearer true half-plane: y = 0 (z >= 0 side) and z = 0 (y >= 0 side)
    auto offsets = [](const std::vector<FC::Vec3>& X, double& far_rms, double& near_rms) {
      double sf = 0., sn = 0.;
      std::size_t nf = 0, nn = 0;
      for(const FC::Vec3& x : X)
      {
        const double d = (std::min)(std::abs(x.y()), std::abs(x.z()));
        const double crease = std::sqrt(x.y() * x.y() + x.z() * x.z());
        if(x.x() < 0.1 || x.x() > 0.9) continue;
        if(crease < 0.05) { sn += d * d; ++nn; }
        else if(crease > 0.15) { sf += d * d; ++nf; }
      }
      far_rms = std::sqrt(sf / double(nf));
      near_rms = std::sqrt(sn / double(nn));
    };
    double far0, near0, far1, near1;
    offsets(P, far0, near0);
    FC::Denoise_options d;
    d.radius = 3. * sigma;
    d.iterations = 1;
    auto nb = [&](std::size_t i, std::vector<std::size_t>& out) { engine.neighbors(engine.points()[i], d.radius, 256, out); };
    std::vector<FC::Vec3> Q = P;
    expect(FC::bilateral_denoise<CGAL::Sequential_tag>(Q, nb, d), tag + "runs");
    offsets(Q, far1, near1);
    std::cout << tag << "RMS offset away from the crease " << far0 << " -> " << far1 << ", within 0.05 of it " << near0
              << " -> " << near1 << std::endl;
    expect(far1 < 0.7 * far0, tag + "RMS offset away from the crease below 0.7 of the input's, got " + str(far1 / far0));
    expect(near1 < 0.8 * near0, tag + "RMS offset near the crease lowered by a fifth, got " + str(near1 / near0));
    std::vector<FC::Vec3> Qp = P;
    FC::bilateral_denoise<CGAL::Parallel_if_available_tag>(Qp, nb, d);
    expect(Qp == Q, tag + "parallel and sequential filters give identical points");
    std::vector<FC::Vec3> R = P;
    FC::Denoise_options bad = d;
    bad.radius = 0.;
    expect(!FC::bilateral_denoise<CGAL::Sequential_tag>(R, nb, bad) && R == P, tag + "radius 0 refused, points unchanged");
    bad = d;
    bad.sharpness_angle = 90.;
    expect(!FC::bilateral_denoise<CGAL::Sequential_tag>(R, nb, bad) && R == P, tag + "angle 90 refused, points unchanged");
  }
  {
    const std::string tag = "extraction with denoising: ";
    std::vector<Point> pts = two_planes_points(20000, 90., 0.01 * dB, 5);
    QMP::Feature_curves_3<K> r = QMP::extract_feature_curves<CGAL::Sequential_tag>(pts);
    expect(r.denoising_radius == 0. && r.residual_noise_scale == 0.,
           tag + "a sparse noisy cloud (filter balls of fewer than 100 points) is not denoised by default");
    std::vector<Point> clean = two_planes_points(20000, 90., 0., 5);
    QMP::Feature_curves_3<K> c = QMP::extract_feature_curves<CGAL::Sequential_tag>(clean, QMP::parameters::denoising_iterations(1u));
    expect(c.denoising_radius == 0., tag + "a noise-free cloud is not denoised");
    bool thrown = false;
    try { QMP::extract_feature_curves<CGAL::Sequential_tag>(pts, QMP::parameters::denoising_radius(-1., QMP::parameters::denoising_iterations(1u))); }
    catch(const QMP::Bad_input_error&) { thrown = true; }
    expect(thrown, tag + "a negative denoising_radius is a Bad_input_error");
  }
  {
    // free borders: the points of the squares' borders are found, none elsewhere (k = 48,
    // 120 degrees; with k = 24 about 40 of 16000 points inside the squares passed the test).
    // The noisy cloud is denoised first, as in the extraction.
    const std::string tag = "border points, two squares at 135 degrees, 16000 points: ";
    for(double level : { 0., 0.02 })
    {
      std::vector<Point> pts = two_planes_points(16000, 135., level * dB, 24);
      std::vector<FC::Vec3> P;
      for(const Point& p : pts) P.emplace_back(p.x(), p.y(), p.z());
      if(level > 0.)
      {
        FC::Rmls_options o;
        o.radius = 3. * 0.53 * level * dB;
        FC::Rmls_engine<K> engine(pts, o);
        FC::Denoise_options d;
        d.radius = o.radius;
        d.iterations = 1;
        FC::bilateral_denoise<CGAL::Parallel_if_available_tag>(
            P, [&](std::size_t i, std::vector<std::size_t>& out) { engine.neighbors(engine.points()[i], d.radius, 256, out); }, d);
        for(std::size_t i = 0; i < P.size(); ++i) pts[i] = Point(P[i].x(), P[i].y(), P[i].z());
      }
      FC::Point_search<K> search(pts);
      const std::vector<unsigned char> b = FC::border_points<CGAL::Parallel_if_available_tag>(
          P, [&](std::size_t i, std::vector<std::size_t>& out) { search.k_nearest(pts[i], 48, out); });
      std::size_t at_border = 0, inside = 0;
      for(std::size_t i = 0; i < P.size(); ++i)
      {
        if(!b[i]) continue;
        const double v = std::sqrt(P[i].y() * P[i].y() + P[i].z() * P[i].z());
        (P[i].x() < 0.05 || P[i].x() > 0.95 || v > 0.95 ? at_border : inside) += 1;
      }
      const std::string t = tag + "noise " + str(level) + " d_B: ";
      expect(at_border > 100, t + "more than 100 points on the borders, got " + std::to_string(at_border));
      expect(inside == 0, t + "none inside the squares, got " + std::to_string(inside));
    }
  }
#ifndef QMP_TEST_SANITIZED
  {
    // no curve along the free borders of sparse denoised clouds (without the border test, 4 of
    // these 6 clouds gave curves up to 0.57 d_B from the crease)
    const std::string tag = "two squares at 135 degrees, 16000 points, noise 0.02 d_B, denoised: ";
    for(unsigned seed : { 21u, 24u, 25u })
    {
      std::vector<Point> pts = two_planes_points(16000, 135., l, seed);
      QMP::Feature_curves_3<K> r = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(
          pts, QMP::parameters::denoising_iterations(1u));
      const QMP::Feature_accuracy acc = crease_accuracy(r, dB);
      const std::string t = tag + "seed " + std::to_string(seed) + ": ";
      expect(r.border_points > 0, t + "border points found");
      expect(!r.curves.empty() && acc.max < 0.03, t + "curves, all within 0.03 d_B of the crease, got " +
                                                   std::to_string(r.curves.size()) + ", max " + str(acc.max));
    }
    QMP::Feature_curves_3<K> cube = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(
        cube_points(24000, 0.01 * dB, 7), QMP::parameters::denoising_iterations(1u));
    expect(cube.denoising_radius > 0. && cube.border_points == 0,
           "noisy cube, denoised: no border point on a closed surface, got " + std::to_string(cube.border_points));
    expect(cube.curves.size() == 12, "noisy cube, denoised: 12 curves, got " + std::to_string(cube.curves.size()));
  }
  {
    // dense enough for the automatic choice (filter balls of about 250 points, at least 100): denoised by default,
    // the same as with one pass asked for
    const std::string tag = "two planes, 80000 points, uniform noise 0.02 d_B, denoised: ";
    std::vector<Point> pts = two_planes_points(80000, 90., l, 31);
    QMP::Feature_curves_3<K> par = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts);
    QMP::Feature_curves_3<K> seq = QMP::extract_feature_curves<CGAL::Sequential_tag>(pts);
    QMP::Feature_curves_3<K> one =
      QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts, QMP::parameters::denoising_iterations(1u));
    expect(same_result(par, one), tag + "the default is one pass here");
    expect(par.denoising_radius > 0. && par.residual_noise_scale < 0.7 * par.noise_scale,
           tag + "denoised, residual noise below 0.7 of the input's, got " + str(par.residual_noise_scale / par.noise_scale));
    expect(par.curves.size() == 1, tag + "1 curve, got " + std::to_string(par.curves.size()));
    expect(same_result(par, seq), tag + "parallel and sequential runs give identical curves");
    expect_crease(crease_accuracy(par, dB), tag, 0.004, 0.02, 0.95);
  }
#endif
}

// A shallow edge (two planes at 140 degrees: a dihedral angle of 40 degrees) with noise 0.02 d_B:
// the plane of the robust search holds most of both sides (the far side's offset grows as
// sin 40 deg of the distance to the edge), so few balls give two surfaces. The fold test of
// single-surface balls (fold_gain, Rmls_engine::fold()) finds the edge there. Measured on seeds
// 21 / 24 / 25, coverage@0.01 without -> with the test: 0.17 / 0.67 / 0.36 -> 0.99 / 0.98 / 1.00,
// edge points 40 / 60 / 39 -> 1191 / 1316 / 1111, max 0.015 / 0.005 / 0.006 -> 0.011 / 0.005 /
// 0.004 d_B. A fold gain outside [0, 1) is refused.
static void test_shallow_edge()
{
  const double dB = std::sqrt(3.), l = 0.02 * dB;
  const std::string tag = "two planes at 140 degrees, uniform noise 0.02 d_B: ";
  double without = 0.;
  for(unsigned seed : { 21u, 24u, 25u })
  {
    std::vector<Point> pts = two_planes_points(16000, 140., l, seed);
    QMP::Feature_curves_3<K> r = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts);
    const std::string t = tag + "seed " + std::to_string(seed) + ": ";
    expect(r.curves.size() == 1, t + "1 curve, got " + std::to_string(r.curves.size()));
    expect_crease(crease_accuracy(r, dB), t, 0.004, 0.015, 0.95);
    QMP::Feature_curves_3<K> off =
      QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(pts, QMP::parameters::fold_gain(0.));
    without += crease_accuracy(off, dB).coverage[1] / 3.;
    expect(off.edge_points * 5 < r.edge_points, t + "the fold test adds most edge points: " +
           std::to_string(off.edge_points) + " without it, " + std::to_string(r.edge_points) + " with it");
  }
  std::cout << tag << "mean coverage@0.01 without the fold test " << without << std::endl;
  expect(without < 0.8, tag + "without the fold test the mean coverage@0.01 is below 0.8, got " + str(without));
  bool thrown = false;
  try { QMP::extract_feature_curves(two_planes_points(2000, 140., l, 21), QMP::parameters::fold_gain(1.)); }
  catch(const QMP::Bad_input_error&) { thrown = true; }
  expect(thrown, tag + "fold_gain(1): Bad_input_error");
}

// Bending candidates (fold_bend): on fandisk the mean residual (tau) is raised by the many
// steep edges, and the balls of its shallow curves stay below it. Simulated here with tau set
// to twice the automatic one on two planes at 140 degrees, noise 0.02 d_B: the residual
// selects no candidate, the bend of the MLS quadric about 1000-1200 (measured on seeds 21 / 24 /
// 25: coverage@0.01 0.98 / 1.00 / 1.00, max 0.012 / 0.013 / 0.007 d_B; without them no curve).
static void test_bending_candidates(const std::vector<unsigned>& seeds)
{
  const double dB = std::sqrt(3.), l = 0.02 * dB;
  const std::string tag = "two planes at 140 degrees, noise 0.02 d_B, twice the automatic tau: ";
  for(unsigned seed : seeds)
  {
    const std::vector<Point> pts = two_planes_points(16000, 140., l, seed);
    double tau = 0.;
    {
      QMP::Feature_curve_extractor<K, CGAL::Parallel_if_available_tag> x(pts);
      x.select_candidates();
      tau = 2. * x.result().tau;
    }
    const std::string t = tag + "seed " + std::to_string(seed) + ": ";
    QMP::Feature_curves_3<K> r = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(
      pts, QMP::parameters::residual_threshold(tau));
    expect(r.bend_candidates > 500 && r.bend_candidates == r.candidates,
           t + "every candidate is a bending one (more than 500), got " + std::to_string(r.bend_candidates) + " of " +
           std::to_string(r.candidates));
    expect(r.curves.size() == 1, t + "1 curve, got " + std::to_string(r.curves.size()));
    expect_crease(crease_accuracy(r, dB), t, 0.006, 0.02, 0.95);
    QMP::Feature_curves_3<K> off = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(
      pts, QMP::parameters::fold_bend(0., QMP::parameters::residual_threshold(tau)));
    expect(off.bend_candidates == 0 && off.curves.empty(),
           t + "fold_bend(0): no bending candidate and no curve, got " + std::to_string(off.bend_candidates) + " and " +
           std::to_string(off.curves.size()));
  }
}

// The rounding filter (max_rounding): two half-planes at 90 degrees joined by a fillet of radius
// 0.05 (0.58 R), noise 0.01 d_B. The noisy path takes the fillet for an edge (one curve on each
// seed without the filter), the rounding of its projections is positive and the filter drops
// it; the sharp edge keeps its curve. Measured (seeds 1-3): fillets of radius 0.03-0.08 give no
// curve, radius 0 gives one.
static void test_rounded_edge(const std::vector<unsigned>& seeds)
{
  const double dB = std::sqrt(3.), l = 0.01 * dB;
  const std::string tag = "two planes at 90 degrees, noise 0.01 d_B, ";
  for(unsigned seed : seeds)
  {
    const std::string t = tag + "seed " + std::to_string(seed) + ": ";
    const std::vector<Point> round = fillet_points(16000, 0.05, l, seed);
    QMP::Feature_curves_3<K> r = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(round);
    expect(r.curves.empty() && r.rounded >= 1, t + "fillet of radius 0.05: no curve, at least one polyline dropped as "
           "rounded, got " + std::to_string(r.curves.size()) + " curves and " + std::to_string(r.rounded));
    QMP::Feature_curves_3<K> off = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(
      round, QMP::parameters::max_rounding(std::numeric_limits<double>::infinity()));
    expect(!off.curves.empty() && off.rounded == 0,
           t + "fillet, max_rounding(inf): at least one curve, got " + std::to_string(off.curves.size()));
    QMP::Feature_curves_3<K> sharp = QMP::extract_feature_curves<CGAL::Parallel_if_available_tag>(fillet_points(16000, 0., l, seed));
    expect(sharp.curves.size() == 1 && sharp.rounded == 0,
           t + "sharp edge: 1 curve, none dropped as rounded, got " + std::to_string(sharp.curves.size()) + " and " +
           std::to_string(sharp.rounded));
    expect_crease(crease_accuracy(sharp, dB), t + "sharp edge: ", 0.004, 0.015, 0.95);
  }
  const std::vector<Point> small = two_planes_points(2000, 90., l, 1);
  for(double bad : { -1., std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity() })
  {
    bool thrown = false;
    try { QMP::extract_feature_curves(small, QMP::parameters::fold_bend(bad)); }
    catch(const QMP::Bad_input_error&) { thrown = true; }
    expect(thrown, "fold_bend(" + str(bad) + "): Bad_input_error");
  }
  bool thrown = false;
  try { QMP::extract_feature_curves(small, QMP::parameters::max_rounding(std::numeric_limits<double>::quiet_NaN())); }
  catch(const QMP::Bad_input_error&) { thrown = true; }
  expect(thrown, "max_rounding(NaN): Bad_input_error");
}

int main()
{
  test_two_planes_noisy();
#ifndef QMP_TEST_SANITIZED
  // the largest cloud of the suite: Release run only (the sanitized build runs the noisy
  // path on the two planes above; all three took 230 s there against 17.6 s in Release; the
  // refit test: six clouds of 16000 points)
  test_cube_noisy();
  test_two_planes_refit();
  test_two_planes_dense();
  test_candidate_stride();
  test_bending_candidates({ 21u, 24u, 25u });
  test_rounded_edge({ 1u, 2u, 3u });
#else
  test_bending_candidates({ 21u });
  test_rounded_edge({ 1u });
#endif
  test_refit_by_side();
  test_sparse_search();
  test_identifiers();
  test_cube_coarse_clean();
  test_noise_estimate();
  test_denoising();
  test_shallow_edge();
  return report();
}
