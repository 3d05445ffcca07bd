// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: local least-squares surfaces of the (robust) MLS of seed 3.1:
// a reference plane H(n, q) (Eq. 3.1) and a bivariate polynomial height
// field g over it (Eq. 3.2), both with optional Gaussian weights.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_LOCAL_FIT_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_LOCAL_FIT_H

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Feature_curves {

typedef Eigen::Vector3d Vec3;

/// Deterministic, platform-independent pseudo-random numbers (splitmix64).
struct Splitmix64
{
  std::uint64_t state;
  explicit Splitmix64(std::uint64_t seed) : state(seed) {}
  std::uint64_t next()
  {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /// uniform in [0, n)
  std::size_t below(std::size_t n) { return std::size_t(next() % std::uint64_t(n)); }
  /// uniform in [0, 1)
  double uniform() { return double(next() >> 11) * (1.0 / 9007199254740992.0); }
};

inline std::uint64_t hash_seed(std::uint64_t seed, std::uint64_t index)
{
  Splitmix64 g(seed ^ (index * 0xD1B54A32D192ED03ull));
  g.next();
  return g.next();
}

/// Principal component analysis of a (weighted) point set.
struct Pca_3
{
  Vec3 centroid = Vec3::Zero();
  Vec3 axis[3];            // axis[0]: largest eigenvalue ... axis[2]: smallest
  double lambda[3] = {0, 0, 0};
  bool valid = false;

  /// lambda0 / (lambda0 + lambda1 + lambda2), the correlation of seed 3.2.2-3.2.3.
  double correlation() const
  {
    double s = lambda[0] + lambda[1] + lambda[2];
    return (s > 0) ? lambda[0] / s : 0.;
  }
};

template <class IndexRange, class WeightFunction>
Pca_3 compute_pca(const std::vector<Vec3>& pts, const IndexRange& idx, WeightFunction w)
{
  Pca_3 r;
  double wsum = 0;
  Vec3 c = Vec3::Zero();
  for(std::size_t i : idx) { double wi = w(i); c += wi * pts[i]; wsum += wi; }
  if(!(wsum > 0)) return r;
  c /= wsum;
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for(std::size_t i : idx)
  {
    Vec3 d = pts[i] - c;
    cov.noalias() += w(i) * (d * d.transpose());
  }
  cov /= wsum;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(cov);
  if(es.info() != Eigen::Success) return r;
  r.centroid = c;
  for(int k = 0; k < 3; ++k)
  {
    r.lambda[k] = (std::max)(0., es.eigenvalues()(2 - k));
    r.axis[k] = es.eigenvectors().col(2 - k);
  }
  r.valid = std::isfinite(r.lambda[0]);
  return r;
}

template <class IndexRange>
Pca_3 compute_pca(const std::vector<Vec3>& pts, const IndexRange& idx)
{
  return compute_pca(pts, idx, [](std::size_t) { return 1.; });
}

/// A local surface: a height field g(u, v) of degree 1 or 2 over the
/// reference plane through `origin` spanned by `e1`, `e2`, with normal `n`.
/// Coordinates are divided by `scale` for conditioning.
struct Local_surface
{
  Vec3 origin = Vec3::Zero(), e1 = Vec3::UnitX(), e2 = Vec3::UnitY(), n = Vec3::UnitZ();
  double scale = 1.;
  double c[6] = {0, 0, 0, 0, 0, 0};   // g = c0 + c1 u + c2 v + c3 u^2 + c4 u v + c5 v^2
  int degree = 1;
  std::size_t support = 0;             // number of points the surface was fit to
  double band = 0;                     // inlier half-width used by the robust fit

  /// signed implicit value F(x) = <x - origin, n> - scale * g(u, v): the
  /// offset of x from the height field along n.
  double value(const Vec3& x) const
  {
    if(degree == 1) return (x - origin).dot(n);   // a plane: g = 0
    Vec3 d = (x - origin) / scale;
    double u = d.dot(e1), v = d.dot(e2), h = d.dot(n);
    return scale * (h - height(u, v));
  }

  double height(double u, double v) const
  {
    return c[0] + c[1] * u + c[2] * v + c[3] * u * u + c[4] * u * v + c[5] * v * v;
  }

  /// gradient of F at x
  Vec3 gradient(const Vec3& x) const
  {
    Vec3 d = (x - origin) / scale;
    double u = d.dot(e1), v = d.dot(e2);
    double gu = c[1] + 2 * c[3] * u + c[4] * v;
    double gv = c[2] + c[4] * u + 2 * c[5] * v;
    return n - gu * e1 - gv * e2;
  }

  /// first-order distance estimate |F| / |grad F|
  double distance(const Vec3& x) const
  {
    Vec3 g = gradient(x);
    double gn = g.norm();
    return (gn > 0) ? std::abs(value(x)) / gn : std::abs(value(x));
  }

  /// unit normal of the surface near x
  Vec3 normal(const Vec3& x) const { return gradient(x).normalized(); }
};

/// Fits a reference plane (weighted PCA) and then a polynomial of degree
/// `degree` (1 or 2) to the points `idx` with weights `w`. Falls back to
/// degree 1 when there are too few points for a stable quadric. Returns
/// false when the points do not span a plane (all identical or collinear).
template <class IndexRange, class WeightFunction>
bool fit_local_surface(const std::vector<Vec3>& pts, const IndexRange& idx, WeightFunction w,
                       double scale, int degree, Local_surface& s)
{
  Pca_3 pca = compute_pca(pts, idx, w);
  if(!pca.valid) return false;
  double tiny = 1e-24 * scale * scale;
  if(!(pca.lambda[1] > tiny)) return false;           // identical or collinear points
  s.origin = pca.centroid;
  s.e1 = pca.axis[0];
  s.e2 = pca.axis[1];
  s.n = s.e1.cross(s.e2).normalized();
  s.scale = scale;
  s.support = 0;
  for(std::size_t i : idx) { (void)i; ++s.support; }
  for(double& ci : s.c) ci = 0;
  s.degree = 1;
  if(degree < 2 || s.support < 10)
    return true; // the PCA plane is the weighted least-squares plane: g = 0

  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> b = Eigen::Matrix<double, 6, 1>::Zero();
  for(std::size_t i : idx)
  {
    Vec3 d = (pts[i] - s.origin) / scale;
    double u = d.dot(s.e1), v = d.dot(s.e2), h = d.dot(s.n);
    Eigen::Matrix<double, 6, 1> m;
    m << 1, u, v, u * u, u * v, v * v;
    double wi = w(i);
    A.noalias() += wi * (m * m.transpose());
    b.noalias() += wi * h * m;
  }
  Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(A);
  if(ldlt.info() != Eigen::Success) return true;
  // refuse an ill-conditioned quadric (points nearly on a curve)
  Eigen::Matrix<double, 6, 1> diag = ldlt.vectorD();
  double dmax = diag.cwiseAbs().maxCoeff(), dmin = diag.cwiseAbs().minCoeff();
  if(!(dmin > 1e-10 * dmax)) return true;
  Eigen::Matrix<double, 6, 1> x = ldlt.solve(b);
  if(!x.allFinite()) return true;
  for(int k = 0; k < 6; ++k) s.c[k] = x(k);
  s.degree = 2;
  return true;
}

template <class IndexRange>
bool fit_local_surface(const std::vector<Vec3>& pts, const IndexRange& idx, double scale,
                       int degree, Local_surface& s)
{
  return fit_local_surface(pts, idx, [](std::size_t) { return 1.; }, scale, degree, s);
}

} // namespace Feature_curves
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_LOCAL_FIT_H
