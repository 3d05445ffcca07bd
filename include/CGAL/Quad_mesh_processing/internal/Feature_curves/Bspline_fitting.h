// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: least-squares cubic B-spline fitting with iterative knot
// insertion at the midpoints of consecutive nodal values (seed 3.2.5).

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_BSPLINE_FITTING_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_BSPLINE_FITTING_H

#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Bspline_basis.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Local_fit.h>

#include <Eigen/Dense>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Feature_curves {

struct Bspline_fit
{
  std::vector<double> knots;
  std::vector<Vec3> control_points;
  std::size_t refinements = 0;
  double max_deviation = 0;   // largest |p_e - p_s| at the last check

  Vec3 evaluate(double u) const
  {
    std::size_t s = find_knot_span(knots, 3, u);
    std::vector<double> N;
    basis_functions(knots, 3, s, u, N);
    Vec3 x = Vec3::Zero();
    for(int j = 0; j <= 3; ++j) x += N[std::size_t(j)] * control_points[s - 3 + std::size_t(j)];
    return x;
  }
};

// Least-squares control points for the current knots; the first and last
// control points are fixed to `first` and `last`.
inline bool solve_control_points(const std::vector<Vec3>& pts, const std::vector<double>& u,
                                 const Vec3& first, const Vec3& last, Bspline_fit& f)
{
  const std::size_t n = f.knots.size() - 4;          // number of control points
  const std::size_t nf = n - 2;                       // free ones
  f.control_points.assign(n, Vec3::Zero());
  f.control_points.front() = first;
  f.control_points.back() = last;
  if(nf == 0) return true;
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(Eigen::Index(nf), Eigen::Index(nf));
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(Eigen::Index(nf), 3);
  std::vector<double> N;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    std::size_t s = find_knot_span(f.knots, 3, u[i]);
    basis_functions(f.knots, 3, s, u[i], N);
    Vec3 rhs = pts[i];
    for(int j = 0; j <= 3; ++j)
    {
      std::size_t c = s - 3 + std::size_t(j);
      if(c == 0) rhs -= N[std::size_t(j)] * first;
      else if(c == n - 1) rhs -= N[std::size_t(j)] * last;
    }
    for(int a = 0; a <= 3; ++a)
    {
      std::size_t ca = s - 3 + std::size_t(a);
      if(ca == 0 || ca == n - 1) continue;
      B.row(Eigen::Index(ca - 1)) += N[std::size_t(a)] * rhs.transpose();
      for(int b = 0; b <= 3; ++b)
      {
        std::size_t cb = s - 3 + std::size_t(b);
        if(cb == 0 || cb == n - 1) continue;
        A(Eigen::Index(ca - 1), Eigen::Index(cb - 1)) += N[std::size_t(a)] * N[std::size_t(b)];
      }
    }
  }
  Eigen::LDLT<Eigen::MatrixXd> ldlt(A);
  Eigen::VectorXd d = ldlt.vectorD().cwiseAbs();
  bool ok = ldlt.info() == Eigen::Success && d.minCoeff() > 1e-12 * (std::max)(1e-300, d.maxCoeff());
  Eigen::MatrixXd X;
  if(ok)
    X = ldlt.solve(B);
  else
  {
    // rank deficient (a span without data): add a small second-difference
    // smoothing term, which only acts on the undetermined directions.
    const double amax = A.diagonal().maxCoeff();
    double lambda = (amax > 0) ? 1e-8 * amax : 1.;
    Eigen::MatrixXd Ar = A;
    Eigen::MatrixXd Br = B;
    for(std::size_t c = 1; c + 1 < n; ++c)
    {
      // (P_{c-1} - 2 P_c + P_{c+1})^2 for every interior c, in free indices
      long idx[3] = {long(c) - 1, long(c), long(c) + 1};
      double w[3] = {1., -2., 1.};
      for(int a = 0; a < 3; ++a)
      {
        std::size_t ca = std::size_t(idx[a]);
        if(ca == 0 || ca == n - 1) continue;
        Vec3 fixed = Vec3::Zero();
        for(int b = 0; b < 3; ++b)
        {
          std::size_t cb = std::size_t(idx[b]);
          if(cb == 0) fixed += w[b] * first;
          else if(cb == n - 1) fixed += w[b] * last;
          else Ar(Eigen::Index(ca - 1), Eigen::Index(cb - 1)) += lambda * w[a] * w[b];
        }
        Br.row(Eigen::Index(ca - 1)) -= lambda * w[a] * fixed.transpose();
      }
    }
    X = Ar.ldlt().solve(Br);
  }
  if(!X.allFinite()) return false;
  for(std::size_t c = 0; c < nf; ++c) f.control_points[c + 1] = X.row(Eigen::Index(c)).transpose();
  return true;
}

/// Fits a cubic B-spline to points with parameters in [0, 1]: starts from
/// the single Bezier span {0,0,0,0,1,1,1,1}, compares the curve with the
/// Gaussian-weighted average of the data (fall-off `falloff`) at the
/// midpoints of consecutive nodal values, inserts every midpoint where they
/// differ by `tolerance` or more, refits, and stops when nothing is inserted.
inline bool fit_cubic_bspline(const std::vector<Vec3>& in_pts, const std::vector<double>& in_u,
                              const Vec3& first, const Vec3& last, double tolerance, double falloff,
                              std::size_t max_refinements, Bspline_fit& f)
{
  f.knots = {0, 0, 0, 0, 1, 1, 1, 1};
  f.refinements = 0;
  if(in_pts.size() != in_u.size()) return false;
  if(!(falloff > 0) || !(tolerance > 0)) return false;
  // data sorted by parameter (clamped to [0, 1])
  std::vector<std::size_t> order(in_u.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return in_u[a] < in_u[b]; });
  std::vector<Vec3> pts;
  std::vector<double> u;
  for(std::size_t i : order)
  {
    if(!in_pts[i].allFinite() || !std::isfinite(in_u[i])) return false;
    pts.push_back(in_pts[i]);
    u.push_back((std::min)(1., (std::max)(0., in_u[i])));
  }
  const std::vector<double>& su = u;
  const double a2 = falloff * falloff;
  // control points must stay near the data: a fit whose control polygon
  // leaves the data's bounding box enlarged by its diagonal is rejected as
  // ill-conditioned, and the previous knot vector is kept
  Eigen::AlignedBox3d box;
  box.extend(first);
  box.extend(last);
  for(const Vec3& p : pts) box.extend(p);
  const double margin = (std::max)(box.diagonal().norm(), tolerance);
  box.min().array() -= margin;
  box.max().array() += margin;
  auto sane = [&](const Bspline_fit& g) {
    for(const Vec3& c : g.control_points)
      if(!c.allFinite() || !box.contains(c)) return false;
    return true;
  };
  Bspline_fit previous;
  bool have_previous = false;
  for(;;)
  {
    if(!solve_control_points(pts, u, first, last, f) || !sane(f))
    {
      if(!have_previous) return false;
      f = previous;
      return true;
    }
    previous = f;
    have_previous = true;
    if(pts.empty() || f.refinements >= max_refinements) return true;
    const std::size_t n = f.knots.size() - 4;
    std::vector<double> nodal(n);
    for(std::size_t i = 0; i < n; ++i)
      nodal[i] = (f.knots[i] + f.knots[i + 1] + f.knots[i + 2] + f.knots[i + 3]) / 4.;
    std::vector<double> inserted;
    f.max_deviation = 0;
    for(std::size_t i = 0; i + 1 < n; ++i)
    {
      const double um = 0.5 * (nodal[i] + nodal[i + 1]);
      // weighted average of the data around um, over points within 4 fall-offs
      auto lo = std::lower_bound(su.begin(), su.end(), um - 4 * falloff);
      auto hi = std::upper_bound(su.begin(), su.end(), um + 4 * falloff);
      if(hi - lo < 4) continue;  // too little data to decide
      Vec3 pe = Vec3::Zero();
      double ws = 0;
      for(std::size_t j = std::size_t(lo - su.begin()); j < std::size_t(hi - su.begin()); ++j)
      {
        double d = u[j] - um;
        double w = std::exp(-d * d / a2);
        pe += w * pts[j];
        ws += w;
      }
      if(!(ws > 0)) continue;
      pe /= ws;
      double dev = (pe - f.evaluate(um)).norm();
      f.max_deviation = (std::max)(f.max_deviation, dev);
      if(dev < tolerance) continue;
      // insert um unless it is a knot already or its new spans would hold
      // too few data points to stay determined
      std::size_t s = find_knot_span(f.knots, 3, um);
      double k0 = f.knots[s], k1 = f.knots[s + 1];
      if(um - k0 < 1e-9 || k1 - um < 1e-9) continue;
      std::size_t left = std::size_t(std::lower_bound(su.begin(), su.end(), um) - std::lower_bound(su.begin(), su.end(), k0));
      std::size_t right = std::size_t(std::lower_bound(su.begin(), su.end(), k1) - std::lower_bound(su.begin(), su.end(), um));
      if(left < 4 || right < 4) continue;
      inserted.push_back(um);
    }
    if(inserted.empty()) return true;
    f.knots.insert(f.knots.end(), inserted.begin(), inserted.end());
    std::sort(f.knots.begin(), f.knots.end());
    ++f.refinements;
  }
}

} // namespace Feature_curves
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_BSPLINE_FITTING_H
