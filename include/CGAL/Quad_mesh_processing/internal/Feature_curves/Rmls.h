// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: the MLS residual of seed 3.2.1 and the robust MLS (forward
// search, least quantile of squares) of seed 3.1 / Fleishman, Cohen-Or and
// Silva 2005, plus Newton projection onto the intersection of two or three
// of its surfaces (seed 3.2.2 and 3.2.4).

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_RMLS_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_RMLS_H

#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Local_fit.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Point_search.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Feature_curves {

/// Parameters of the robust MLS, see the user manual for their meaning.
struct Rmls_options
{
  double radius = 1.;              // neighbourhood radius R
  double gaussian_scale = 0.5;     // h, as a fraction of R (theta(s) = exp(-s^2/h^2))
  std::size_t trials = 24;         // random initial fits per surface (least quantile of squares)
  std::size_t initial_size = 10;   // points in an initial fit (at least) ...
  double initial_fraction = 0.15;  // ... and at least this share of the neighbourhood
  double quantile = 0.3;           // quantile minimised by the initial fit
  double kappa = 3.0;              // forward search stops beyond kappa * robust sigma
  double noise_floor = 2e-3;       // minimal inlier band, as a fraction of R
  double min_support = 0.1;        // a surface needs this share of the neighbourhood ...
  std::size_t min_points = 8;      // ... and at least this many points
  double min_angle_deg = 30.;      // two surfaces must differ by this normal angle
  std::size_t max_surfaces = 4;
  std::size_t max_neighbors = 256; // larger neighbourhoods are thinned (every k-th point, by index)
  std::uint64_t seed = 0;
};

template <class GeomTraits>
class Rmls_engine
{
public:
  typedef typename GeomTraits::Point_3 Point_3;

  Rmls_engine(const std::vector<Point_3>& points, const Rmls_options& opt)
    : opt_(opt), search_(points)
  {
    pts_.reserve(points.size());
    for(const Point_3& p : points)
      pts_.push_back(Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
  }

  const Rmls_options& options() const { return opt_; }
  const std::vector<Vec3>& points() const { return pts_; }
  const Point_search<GeomTraits>& search() const { return search_; }

  static Point_3 to_point(const Vec3& v) { return Point_3(v.x(), v.y(), v.z()); }

  void neighbors(const Vec3& x, double r, std::vector<std::size_t>& out) const
  {
    search_.in_ball(to_point(x), r, out);
    if(out.size() > opt_.max_neighbors)
    {
      // deterministic thinning; the indices are sorted and the input order is
      // unrelated to the geometry for scans and samplings alike
      const double step = double(out.size()) / double(opt_.max_neighbors);
      std::vector<std::size_t> thin;
      thin.reserve(opt_.max_neighbors);
      for(std::size_t k = 0; k < opt_.max_neighbors; ++k) thin.push_back(out[std::size_t(double(k) * step)]);
      out.swap(thin);
    }
  }

  /// r(p) of seed 3.2.1: maximal offset of the neighbourhood from the MLS
  /// polynomial fit around p (Gaussian weights centred at p).
  double residual(std::size_t i) const
  {
    std::vector<std::size_t> nb;
    neighbors(pts_[i], opt_.radius, nb);
    if(nb.size() < 6) return 0.;
    const double h = opt_.gaussian_scale * opt_.radius;
    const Vec3& p = pts_[i];
    Local_surface s;
    auto w = [&](std::size_t j) { return std::exp(-(pts_[j] - p).squaredNorm() / (h * h)); };
    if(!fit_local_surface(pts_, nb, w, opt_.radius, 2, s)) return 0.;
    double r = 0;
    for(std::size_t j : nb) r = (std::max)(r, std::abs(s.value(pts_[j])));
    return r;
  }

  /// The RMLS surfaces of the neighbourhood of x, largest first.
  std::vector<Local_surface> surfaces(const Vec3& x, std::uint64_t stream, double radius_factor = 1.) const
  {
    std::vector<Local_surface> result;
    std::vector<std::size_t> remaining;
    neighbors(x, radius_factor * opt_.radius, remaining);
    const std::size_t total = remaining.size();
    const std::size_t need = (std::max)(opt_.min_points,
                                        std::size_t(std::ceil(opt_.min_support * double(total))));
    Splitmix64 rng(hash_seed(opt_.seed, stream));
    const double cos_min = std::cos(opt_.min_angle_deg * 3.14159265358979323846 / 180.);
    std::vector<std::size_t> inliers;
    while(result.size() < opt_.max_surfaces && remaining.size() >= need)
    {
      Local_surface s;
      if(!find_surface(remaining, rng, radius_factor * opt_.radius, s, inliers)) break;
      if(inliers.size() < need) break;
      bool distinct = true;
      for(const Local_surface& o : result)
        if(std::abs(o.n.dot(s.n)) > cos_min) { distinct = false; break; }
      if(!distinct) break;
      result.push_back(s);
      // remove inliers (both sorted)
      std::vector<std::size_t> rest;
      rest.reserve(remaining.size());
      std::set_difference(remaining.begin(), remaining.end(), inliers.begin(), inliers.end(),
                          std::back_inserter(rest));
      remaining.swap(rest);
    }
    return result;
  }

  /// Newton iteration onto the common zero set of the implicit functions of
  /// `sf` (2 or 3 surfaces), started at x (minimum-norm steps).
  bool newton(const std::vector<const Local_surface*>& sf, const Vec3& x0, Vec3& x) const
  {
    const int m = int(sf.size());
    x = x0;
    const double tol = 1e-10 * opt_.radius;
    for(int it = 0; it < 40; ++it)
    {
      Eigen::MatrixXd J(m, 3);
      Eigen::VectorXd F(m);
      for(int k = 0; k < m; ++k)
      {
        F(k) = sf[k]->value(x);
        J.row(k) = sf[k]->gradient(x).transpose();
      }
      if(F.norm() < tol) return x.allFinite();
      Eigen::MatrixXd JJt = J * J.transpose();
      Eigen::FullPivLU<Eigen::MatrixXd> lu(JJt);
      if(lu.rank() < m) return false;
      Vec3 dx = J.transpose() * lu.solve(F);
      if(!dx.allFinite()) return false;
      x -= dx;
      if((x - x0).norm() > 4 * opt_.radius) return false;
    }
    Eigen::VectorXd F(m);
    for(int k = 0; k < m; ++k) F(k) = sf[k]->value(x);
    return F.norm() < 1e-6 * opt_.radius;
  }

  /// Projection of p onto the intersection of the two RMLS surfaces closest
  /// to p (seed 3.2.2). Fails when fewer than two surfaces are found.
  bool project_to_edge(const Vec3& p, const std::vector<Local_surface>& sf, Vec3& e) const
  {
    if(sf.size() < 2) return false;
    std::vector<std::size_t> order(sf.size());
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> d(sf.size());
    for(std::size_t k = 0; k < sf.size(); ++k) d[k] = sf[k].distance(p);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
    std::vector<const Local_surface*> two = {&sf[order[0]], &sf[order[1]]};
    return newton(two, p, e);
  }

  /// Projection of x onto the intersection of three RMLS surfaces (a
  /// corner, seed 3.2.4): the three surfaces closest to x whose normals are
  /// independent.
  bool project_to_corner(const Vec3& x, const std::vector<Local_surface>& sf, Vec3& c) const
  {
    if(sf.size() < 3) return false;
    std::vector<std::size_t> order(sf.size());
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> d(sf.size());
    for(std::size_t k = 0; k < sf.size(); ++k) d[k] = sf[k].distance(x);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
    for(std::size_t a = 0; a < order.size(); ++a)
      for(std::size_t b = a + 1; b < order.size(); ++b)
        for(std::size_t k = b + 1; k < order.size(); ++k)
        {
          const Local_surface &A = sf[order[a]], &B = sf[order[b]], &C = sf[order[k]];
          double det = std::abs(A.n.dot(B.n.cross(C.n)));
          if(det < 0.1) continue;
          std::vector<const Local_surface*> three = {&A, &B, &C};
          if(newton(three, x, c)) return true;
        }
    return false;
  }

private:
  // Least quantile of squares initial fit, then forward search.
  bool find_surface(const std::vector<std::size_t>& cand, Splitmix64& rng, double radius,
                    Local_surface& best_surface, std::vector<std::size_t>& inliers) const
  {
    const std::size_t n = cand.size();
    // the initial patch grows with the neighbourhood so that it spans more than the noise
    const std::size_t k0 = (std::min)(n, (std::max)(opt_.initial_size, std::size_t(opt_.initial_fraction * double(n))));
    std::vector<std::pair<double, std::size_t>> dist(n);
    std::vector<double> res(n);
    std::vector<std::size_t> subset;
    double best_score = std::numeric_limits<double>::infinity();
    Local_surface best;
    bool found = false;
    const std::size_t q = (std::min)(n - 1, std::size_t(opt_.quantile * double(n)));
    for(std::size_t t = 0; t < opt_.trials; ++t)
    {
      const Vec3& c = pts_[cand[rng.below(n)]];
      for(std::size_t j = 0; j < n; ++j) dist[j] = std::make_pair((pts_[cand[j]] - c).squaredNorm(), j);
      std::nth_element(dist.begin(), dist.begin() + (k0 - 1), dist.end());
      subset.clear();
      for(std::size_t j = 0; j < k0; ++j) subset.push_back(cand[dist[j].second]);
      Local_surface s;
      if(!fit_local_surface(pts_, subset, radius, 1, s)) continue;
      for(std::size_t j = 0; j < n; ++j) res[j] = std::abs(s.value(pts_[cand[j]]));
      std::nth_element(res.begin(), res.begin() + q, res.end());
      if(res[q] < best_score) { best_score = res[q]; best = s; found = true; }
    }
    if(!found) return false;

    // forward search: grow the inlier set from the points closest to the best plane
    const double floor = opt_.noise_floor * radius;
    std::vector<std::pair<double, std::size_t>> r(n);
    for(std::size_t j = 0; j < n; ++j) r[j] = std::make_pair(std::abs(best.value(pts_[cand[j]])), j);
    std::sort(r.begin(), r.end());
    std::vector<std::size_t> in;
    for(std::size_t j = 0; j <= q; ++j) in.push_back(cand[r[j].second]);
    std::sort(in.begin(), in.end());
    Local_surface s = best;
    std::vector<double> inres;
    double thr = floor;
    for(int it = 0; it < 20; ++it)
    {
      Local_surface fit;
      if(!fit_local_surface(pts_, in, radius, 2, fit)) break;
      s = fit;
      // the noise scale is estimated once, on the initial inliers: re-estimating
      // it while growing lets a bending quadric absorb the other surface
      if(it == 0)
      {
        inres.clear();
        for(std::size_t j : in) inres.push_back(std::abs(s.value(pts_[j])));
        std::nth_element(inres.begin(), inres.begin() + inres.size() / 2, inres.end());
        // the initial inliers are the smallest residuals of a truncated
        // distribution: their median underestimates sigma, hence the factor 2
        thr = (std::max)(opt_.kappa * 2. * 1.4826 * inres[inres.size() / 2], floor);
      }
      for(std::size_t j = 0; j < n; ++j) r[j] = std::make_pair(std::abs(s.value(pts_[cand[j]])), cand[j]);
      std::sort(r.begin(), r.end());
      std::size_t cap = in.size() + in.size() / 2 + 4;  // limited growth per step
      std::vector<std::size_t> next;
      for(std::size_t j = 0; j < n && r[j].first <= thr && next.size() < cap; ++j) next.push_back(r[j].second);
      std::sort(next.begin(), next.end());
      if(next.size() < 3) break;
      if(next == in) break;
      in.swap(next);
    }
    inliers = in;
    best_surface = s;
    best_surface.support = in.size();
    best_surface.band = thr;
    return true;
  }

  Rmls_options opt_;
  Point_search<GeomTraits> search_;
  std::vector<Vec3> pts_;
};

} // namespace Feature_curves
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_RMLS_H
