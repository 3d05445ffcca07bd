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
#include <memory>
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
  int degree = 2;                  // polynomial degree of the forward-search fits
  bool refine = false;             // refit the two surfaces of an edge projection on the points of their side of the edge
  int refine_iterations = 1;       // with refine: refits, each from the pair of the one before
  int refine_degree = -1;          // with refine: polynomial degree of the refits (-1: `degree`)
  double refine_f_test = 0.;       // with refine_degree 2: a side keeps its plane unless the quadric's
                                   // F statistic exceeds this (0: always the quadric)
  std::size_t refine_neighbors = 0; // with refine: the refits use up to this many points of the ball (0: `max_neighbors`)
  double refine_gap = 0.;          // with refine: the points nearer the line than refine_gap * noise are left out
  double min_refit_angle_deg = 0.; // with refine: no edge where the refit surfaces differ by less (0: no test)
  double fold_gain = 0.;           // with refine and noise: a single surface is tested for a shallow edge (fold()),
                                   // kept when its two sides fit better than a quadric by this share (0: no test)
  bool skip_parallel = false;      // a surface parallel to an earlier one is skipped (else the search stops)
  bool wedges = true;              // two surfaces forming an acute wedge are distinct whatever their normal angle
  double noise = 0.;               // noise scale of the data (robust sigma along the normal), 0 if none:
  double noise_band = 0.4;         // the inlier bands are at least noise_band * kappa * noise
};

template <class GeomTraits>
class Rmls_engine
{
public:
  typedef typename GeomTraits::Point_3 Point_3;

  /// `ids`, if given, gives each point an identifier, a permutation of 0 .. n - 1, and
  /// `positions` its inverse (shared, not copied). The neighbourhoods are then listed,
  /// thinned and subsampled in the order of the identifiers, not of the positions in `points`.
  /// The extractor stores the points along a Hilbert curve (for the memory locality of the
  /// neighbourhoods) with their input indices as identifiers, and so gets the results of the
  /// input order.
  Rmls_engine(const std::vector<Point_3>& points, const Rmls_options& opt,
              std::shared_ptr<const std::vector<std::size_t>> ids = nullptr,
              std::shared_ptr<const std::vector<std::size_t>> positions = nullptr)
    : opt_(opt), search_(points), id_(std::move(ids)), pos_(std::move(positions))
  {
    CGAL_precondition((id_ == nullptr) == (pos_ == nullptr));
    CGAL_precondition(id_ == nullptr || (id_->size() == points.size() && pos_->size() == points.size()));
    pts_.reserve(points.size());
    for(const Point_3& p : points)
      pts_.push_back(Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
    prepare_sparse_search();
  }

  /// the identifier of point i (i itself without identifiers)
  std::size_t id(std::size_t i) const { return id_ ? (*id_)[i] : i; }
  /// the point of identifier k
  std::size_t position(std::size_t k) const { return pos_ ? (*pos_)[k] : k; }
  /// `a` before `b` in the order of the identifiers
  bool before(std::size_t a, std::size_t b) const { return id_ ? (*id_)[a] < (*id_)[b] : a < b; }

  const Rmls_options& options() const { return opt_; }
  const std::vector<Vec3>& points() const { return pts_; }
  const Point_search<GeomTraits>& search() const { return search_; }

  static Point_3 to_point(const Vec3& v) { return Point_3(v.x(), v.y(), v.z()); }

  /// the points within distance r of x, in increasing order of identifiers, thinned to at most
  /// `max_neighbors` of them (every k-th). Balls of radius R and more use the sparse search
  /// when it was prepared (see prepare_sparse_search()) and holds enough of their points.
  void neighbors(const Vec3& x, double r, std::vector<std::size_t>& out) const
  {
    neighbors(x, r, opt_.max_neighbors, out);
  }

  /// the same, thinned to at most `cap` points.
  void neighbors(const Vec3& x, double r, std::size_t cap, std::vector<std::size_t>& out) const
  {
    if(sparse_ && r >= sparse_radius_)
    {
      sparse_->in_ball(to_point(x), r, out, id_ ? &sparse_rank_ : nullptr);
      if(out.size() >= cap)
      {
        thin(out, cap);
        for(std::size_t& k : out) k = sparse_ids_[k];
        return;
      }
    }
    search_.in_ball(to_point(x), r, out, id_.get());
    thin(out, cap);
  }

  /// keeps every k-th of the sorted indices `out` so that at most `max_neighbors` are left.
  void thin(std::vector<std::size_t>& out) const { thin(out, opt_.max_neighbors); }

  /// keeps every k-th of the indices `out` (sorted by identifier) so that at most `cap` are left.
  static void thin(std::vector<std::size_t>& out, std::size_t cap)
  {
    if(out.size() > cap)
    {
      // deterministic thinning; the indices are sorted and the input order is
      // unrelated to the geometry for scans and samplings alike
      const double step = double(out.size()) / double(cap);
      std::vector<std::size_t> thin;
      thin.reserve(cap);
      for(std::size_t k = 0; k < cap; ++k) thin.push_back(out[std::size_t(double(k) * step)]);
      out.swap(thin);
    }
  }

  /// r(p) of seed 3.2.1: maximal offset of the neighbourhood from the MLS
  /// polynomial fit around p (Gaussian weights centred at p).
  double residual(std::size_t i, double* bend = nullptr) const
  {
    if(bend) *bend = 0.;
    Local_surface s;
    std::vector<std::size_t> nb;
    if(!smooth_fit(i, s, &nb)) return 0.;
    double r = 0;
    for(std::size_t j : nb) r = (std::max)(r, std::abs(s.value(pts_[j])));
    // the largest principal curvature of the height field, times R
    if(bend && s.degree == 2) *bend = std::abs(strongest_curvature(s)) * opt_.radius / s.scale;
    return r;
  }

  /// the weighted MLS quadric of the radius-R neighbourhood of point i (the fit of
  /// residual()), with band 0; `nb`, if given, receives the neighbourhood. False when the
  /// neighbourhood has fewer than 6 points or the fit fails.
  bool smooth_fit(std::size_t i, Local_surface& s, std::vector<std::size_t>* nb = nullptr) const
  {
    std::vector<std::size_t> own;
    std::vector<std::size_t>& ball = nb ? *nb : own;
    neighbors(pts_[i], opt_.radius, ball);
    if(ball.size() < 6) return false;
    const double h = opt_.gaussian_scale * opt_.radius;
    const Vec3& p = pts_[i];
    auto w = [&](std::size_t j) { return std::exp(-(pts_[j] - p).squaredNorm() / (h * h)); };
    if(!fit_local_surface(pts_, ball, w, opt_.radius, 2, s)) return false;
    s.band = 0.;
    return true;
  }

  /// median of the absolute offsets of the radius-`radius` neighbourhood of
  /// point i from its weighted MLS quadric (the noise estimate), -1 when the
  /// neighbourhood is too small.
  double residual_median(std::size_t i, double radius) const
  {
    std::vector<std::size_t> nb;
    neighbors(pts_[i], radius, nb);
    if(nb.size() < 12) return -1.;
    const double h = opt_.gaussian_scale * radius;
    const Vec3& p = pts_[i];
    Local_surface s;
    auto w = [&](std::size_t j) { return std::exp(-(pts_[j] - p).squaredNorm() / (h * h)); };
    if(!fit_local_surface(pts_, nb, w, radius, 2, s)) return -1.;
    std::vector<double> r;
    r.reserve(nb.size());
    for(std::size_t j : nb) r.push_back(std::abs(s.value(pts_[j])));
    std::nth_element(r.begin(), r.begin() + std::ptrdiff_t(r.size() / 2), r.end());
    return r[r.size() / 2];
  }

  /// changes the options (the neighbourhood search is kept; the sparse search is prepared
  /// again when the radius or `max_neighbors` changed).
  void set_options(const Rmls_options& o)
  {
    const bool again = o.radius != opt_.radius || o.max_neighbors != opt_.max_neighbors;
    opt_ = o;
    if(again) prepare_sparse_search();
  }

  /// On a dense cloud, balls of radius R may hold many times `max_neighbors` points, and
  /// neighbors() thins them anyway. When the median ball (over 64 evenly strided points)
  /// holds m >= 2 times 4 `max_neighbors`, the queries of radius R and more go to a second
  /// kd-tree on every m-th point (by index, like the thinning), and fall back to the full
  /// tree where that subset has fewer than `max_neighbors` points in the ball. (Fandisk,
  /// 500000 points, noise 0.01 d_B: a third of the time was spent in ball queries of about
  /// 2300 points.)
  void prepare_sparse_search()
  {
    sparse_.reset();
    sparse_ids_.clear();
    sparse_rank_.clear();
    sparse_stride_ = 1;
    sparse_radius_ = opt_.radius;
    const std::size_t n = pts_.size(), probes = 64;
    if(n < 16 * opt_.max_neighbors || !(opt_.radius > 0)) return;
    std::vector<std::size_t> counts, nb;
    for(std::size_t k = 0; k < probes; ++k)
    {
      search_.in_ball(to_point(pts_[position(k * (n / probes))]), opt_.radius, nb);
      counts.push_back(nb.size());
    }
    std::nth_element(counts.begin(), counts.begin() + std::ptrdiff_t(probes / 2), counts.end());
    const std::size_t m = counts[probes / 2] / (4 * opt_.max_neighbors);
    if(m < 2) return;
    sparse_stride_ = m;
    // the points of identifier 0, m, 2m, ..., in the order of the positions (close in memory);
    // sparse_rank_ orders them by identifier
    std::vector<Point_3> subset;
    sparse_rank_.clear();
    for(std::size_t i = 0; i < n; ++i)
      if(id(i) % m == 0)
      {
        sparse_ids_.push_back(i);
        sparse_rank_.push_back(id(i) / m);
        subset.push_back(to_point(pts_[i]));
      }
    sparse_.reset(new Point_search<GeomTraits>(subset));
  }

  /// the number of points of the sparse search, 0 when there is none.
  std::size_t sparse_search_size() const { return sparse_ ? sparse_ids_.size() : 0; }

  /// the stride m of the sparse search (it holds every m-th point), 1 when there is none.
  std::size_t sparse_stride() const { return sparse_stride_; }

  /// The RMLS surfaces of the neighbourhood of x, largest first. If `ball` is given, it
  /// receives that neighbourhood (for project_to_edge(), which refits in the same ball).
  std::vector<Local_surface> surfaces(const Vec3& x, std::uint64_t stream, double radius_factor = 1.,
                                      std::vector<std::size_t>* ball = nullptr) const
  {
    std::vector<Local_surface> result;
    std::vector<std::size_t> remaining;
    neighbors(x, radius_factor * opt_.radius, remaining);
    if(ball) *ball = remaining;
    const std::size_t total = remaining.size();
    const std::size_t need = (std::max)(opt_.min_points,
                                        std::size_t(std::ceil(opt_.min_support * double(total))));
    Splitmix64 rng(hash_seed(opt_.seed, stream));
    const double cos_min = std::cos(opt_.min_angle_deg * 3.14159265358979323846 / 180.);
    std::vector<std::size_t> inliers;
    int duplicates = 0;
    std::vector<std::vector<std::size_t>> support;   // the inliers of each surface of `result`
    while(result.size() < opt_.max_surfaces && remaining.size() >= need)
    {
      Local_surface s;
      if(!find_surface(remaining, rng, radius_factor * opt_.radius, s, inliers)) break;
      if(inliers.size() < need) break;
      bool distinct = true;
      for(std::size_t k = 0; k < result.size() && distinct; ++k)
        if(std::abs(result[k].n.dot(s.n)) > cos_min &&
           !(opt_.wedges && is_wedge(result[k], support[k], s, inliers, x, radius_factor * opt_.radius)))
          distinct = false;
      // a surface parallel to one found before is the rest of it (noise
      // beyond its band, the far side of a thin sheet): drop its points and
      // go on looking for a distinct surface among the others
      if(distinct) { result.push_back(s); support.push_back(inliers); }
      else if(!opt_.skip_parallel || ++duplicates > 2) break;
      // remove inliers (both sorted by identifier)
      std::vector<std::size_t> rest;
      rest.reserve(remaining.size());
      std::set_difference(remaining.begin(), remaining.end(), inliers.begin(), inliers.end(),
                          std::back_inserter(rest), [&](std::size_t a, std::size_t b) { return before(a, b); });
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
  /// to p (seed 3.2.2). Fails when fewer than two surfaces are found. `ball`, if
  /// given, is the neighbourhood of radius R of p (as returned by surfaces()).
  bool project_to_edge(const Vec3& p, const std::vector<Local_surface>& sf, Vec3& e,
                       const std::vector<std::size_t>* ball = nullptr, double* rounding = nullptr) const
  {
    if(rounding) *rounding = std::numeric_limits<double>::quiet_NaN();
    if(sf.size() == 1 && opt_.refine && opt_.fold_gain > 0. && opt_.noise > 0.)
    {
      Local_surface a, b;
      std::vector<std::size_t> nb;
      if(!fold(p, sf[0], a, b, nb)) return false;
      if(rounding) *rounding = this->rounding(p, a, b, nb, (std::max)(sf[0].band, 2.5 * opt_.noise));
      std::vector<const Local_surface*> two = {&a, &b};
      return newton(two, p, e);
    }
    if(sf.size() < 2) return false;
    const std::vector<std::size_t> order = by_distance(sf, p);
    Local_surface a = sf[order[0]], b = sf[order[1]];
    // a refit pair closer than min_refit_angle_deg is one surface, split by noise
    if(opt_.refine && refine_pair(p, a, b, ball) && opt_.min_refit_angle_deg > 0. &&
       std::abs(a.n.dot(b.n)) > std::cos(opt_.min_refit_angle_deg * 3.14159265358979323846 / 180.))
      return false;
    if(rounding && opt_.noise > 0.)
    {
      std::vector<std::size_t> own;
      if(!ball) neighbors(p, opt_.radius, own);
      *rounding = this->rounding(p, a, b, ball ? *ball : own, 2.5 * opt_.noise);
    }
    std::vector<const Local_surface*> two = {&a, &b};
    return newton(two, p, e);
  }

  /// The rounding of the edge where the planes of a and b meet, seen from the points nb near p:
  /// the mean offset of the points within `band` of the plane of their side and within R/4 of
  /// the line along it, towards the inside of the wedge of the two half-planes, in units of the
  /// noise. A sharp edge gives a small negative value (the noise carries points across the
  /// line, where the closer plane takes them), a rounded one a positive value (its arc cuts the
  /// wedge's corner). NaN when the planes are parallel, no point qualifies or there is no noise
  /// scale.
  double rounding(const Vec3& p, const Local_surface& a, const Local_surface& b, const std::vector<std::size_t>& nb,
                  double band) const
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    Wedge wg;
    if(!(opt_.noise > 0.) || !wg.build(a, b, p)) return nan;
    // the normals towards the inside of the wedge
    const Vec3 m = wg.ua + wg.ub;
    const Vec3 na = a.n.dot(m) > 0. ? a.n : Vec3(-a.n), nbn = b.n.dot(m) > 0. ? b.n : Vec3(-b.n);
    double sum = 0.;
    std::size_t n = 0;
    for(std::size_t j : nb)
    {
      double along;
      const bool on_a = wg.on_a(pts_[j], &along);
      if(along > 0.25 * opt_.radius) continue;
      const double off = (pts_[j] - (on_a ? a.origin : b.origin)).dot(on_a ? na : nbn);
      if(std::abs(off) > band) continue;
      sum += off;
      ++n;
    }
    return n ? sum / double(n) / opt_.noise : nan;
  }

  /// Refits two surfaces of the neighbourhood of p on the points of their
  /// own side of the edge: the line where they meet splits the ball into
  /// the half-plane of each surface (its direction from the line, towards
  /// the points only that surface holds within its band), every point goes
  /// to the half-plane its direction from the line is closer to, and is kept
  /// if it lies within the band of that surface (at least 2.5 noise sigmas:
  /// points of a third surface or of another sheet are left out). The side of a
  /// point is decided by its position, not by its residuals: a rule by the
  /// residuals (a point within the bands of both surfaces is left out, or
  /// goes to the closer one) selects the points by their noise along the edge
  /// and tilts the two fits, which rounds the edge (see the user manual).
  ///
  /// With `refine_iterations` > 1 the sides and bands are chosen again from the
  /// refit pair: the band of a first fit tilted by a few degrees cuts the noise of
  /// one end of its side, and the refit inherits part of the tilt. Points nearer
  /// the line than `refine_gap` noise sigmas are left out of every refit: the
  /// noise carries points of both sides past the edge, and these bend the fits
  /// outwards (a quadric most). Returns false, leaving a and b as they are, when
  /// the first refit fails; a later one that fails keeps the refit before it.
  bool refine_pair(const Vec3& p, Local_surface& a, Local_surface& b, const std::vector<std::size_t>* ball = nullptr) const
  {
    std::vector<std::size_t> own;
    const std::size_t cap = refine_cap();
    if(!ball || cap != opt_.max_neighbors) neighbors(p, opt_.radius, cap, own);
    return refine_pair_in(p, a, b, (ball && cap == opt_.max_neighbors) ? *ball : own);
  }

  /// Projection of x onto the intersection of three RMLS surfaces (a
  /// corner, seed 3.2.4): the three surfaces closest to x whose normals are
  /// independent.
  bool project_to_corner(const Vec3& x, const std::vector<Local_surface>& sf, Vec3& c) const
  {
    if(sf.size() < 3) return false;
    const std::vector<std::size_t> order = by_distance(sf, x);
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
  // the number of points of the refits by side (refine_neighbors, or max_neighbors)
  std::size_t refine_cap() const { return opt_.refine_neighbors > 0 ? opt_.refine_neighbors : opt_.max_neighbors; }

  // refine_pair() on the neighbourhood nb of p
  bool refine_pair_in(const Vec3& p, Local_surface& a, Local_surface& b, const std::vector<std::size_t>& nb) const
  {
    const double noise_band = 2.5 * opt_.noise;
    for(int it = 0; it < (std::max)(1, opt_.refine_iterations); ++it)
    {
      // the first band also holds the forward search's bands; the refits have none of their own
      const double band = it == 0 ? (std::max)((std::max)(a.band, b.band), noise_band) : noise_band;
      if(!(band > 0) || !refit_sides(p, nb, band, a, b)) return it > 0;
    }
    return true;
  }

  // A shallow edge in a neighbourhood where the robust search found a single surface s (noisy
  // input; see the manual, "Shallow Edges"). Near an edge of 35 to 65 degrees the band of the
  // first plane holds most of the other side, whose offset grows only as the sine of the
  // dihedral angle. The quadric fitted to the points within twice that band (then twice to its
  // own band) bends along the edge: its fold line is where its slope along the direction of its
  // strongest curvature vanishes. The tangent planes of the quadric half a radius to either side
  // of that line start the refit by side (refine_pair()). The pair is an edge when its planes
  // are at least the feature angle apart and fit the ball better than the quadric: the sum of
  // the squared offsets of every point from the plane of its side, each capped at the band, is
  // at most (1 - fold_gain) times that of the quadric (both models have six parameters; the
  // refit's own quadrics are not used in this comparison, only their reference planes).
  bool fold(const Vec3& p, const Local_surface& s0, Local_surface& a, Local_surface& b, std::vector<std::size_t>& nb) const
  {
    neighbors(p, opt_.radius, refine_cap(), nb);
    const double band = (std::max)(s0.band, 2.5 * opt_.noise);
    // the quadric: fitted within twice the band of s0, then twice within its own band (a refit
    // that fails keeps the fit before it)
    Local_surface s;
    bool fitted = false;
    std::vector<std::size_t> in;
    for(int it = 0; it < 3; ++it)
    {
      const Local_surface& ref = fitted ? s : s0;
      const double limit = fitted ? band : 2. * band;
      in.clear();
      for(std::size_t j : nb)
        if(std::abs(ref.value(pts_[j])) < limit) in.push_back(j);
      Local_surface q;
      if(in.size() < 2 * opt_.min_points || !fit_local_surface(pts_, in, opt_.radius, 2, q) || q.degree < 2) break;
      s = q;
      fitted = true;
    }
    if(!fitted) return false;
    // the fold line of the height field g(u, v) (scaled coordinates): d1 . grad g = 0, d1 the
    // eigenvector of the Hessian with the eigenvalue of largest magnitude
    Eigen::Vector2d d1;
    const double kappa = strongest_curvature(s, &d1);
    if(!(std::abs(kappa) > 0.)) return false;
    const Eigen::Matrix2d H = hessian(s);
    const Vec3 dp = (p - s.origin) / s.scale;
    const Eigen::Vector2d xp(dp.dot(s.e1), dp.dot(s.e2)), g0(s.c[1], s.c[2]);
    const double t = -d1.dot(g0 + H * xp) / kappa;
    if(!(std::abs(t) * s.scale < 0.75 * opt_.radius)) return false;
    const Eigen::Vector2d apex = xp + t * d1;
    const double h = 0.5 * opt_.radius / s.scale;
    Local_surface* side[2] = {&a, &b};
    for(int j = 0; j < 2; ++j)
    {
      const Eigen::Vector2d x2 = apex + (j == 0 ? -h : h) * d1;
      const Vec3 q = s.origin + s.scale * (x2(0) * s.e1 + x2(1) * s.e2 + s.height(x2(0), x2(1)) * s.n);
      Local_surface& pl = *side[j];
      pl = Local_surface();
      pl.degree = 1;
      pl.origin = q;
      pl.n = s.gradient(q);
      if(!(pl.n.norm() > 0.)) return false;
      pl.n.normalize();
      pl.e1 = (std::abs(pl.n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY()).cross(pl.n).normalized();
      pl.e2 = pl.n.cross(pl.e1);
      pl.scale = s.scale;
      pl.band = s0.band;
    }
    if(!refine_pair_in(p, a, b, nb)) return false;
    if(std::abs(a.n.dot(b.n)) > std::cos(opt_.min_angle_deg * 3.14159265358979323846 / 180.)) return false;
    Wedge wg;
    if(!wg.build(a, b, p)) return false;
    double quadric = 0., pair = 0.;
    for(std::size_t j : nb)
    {
      const Vec3& q = pts_[j];
      const double vq = (std::min)(std::abs(s.value(q)), band);
      const double vp = (std::min)(std::abs(wg.on_a(q) ? (q - a.origin).dot(a.n) : (q - b.origin).dot(b.n)), band);
      quadric += vq * vq;
      pair += vp * vp;
    }
    return quadric > 0. && pair <= (1. - opt_.fold_gain) * quadric;
  }

  // the indices of sf by increasing distance of x to the surface (ties keep their order)
  static std::vector<std::size_t> by_distance(const std::vector<Local_surface>& sf, const Vec3& x)
  {
    std::vector<std::size_t> order(sf.size());
    std::iota(order.begin(), order.end(), 0);
    std::vector<double> d(sf.size());
    for(std::size_t k = 0; k < sf.size(); ++k) d[k] = sf[k].distance(x);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
    return order;
  }

  // One refit of refine_pair(): the points of nb within `band` of a (of b) on its side of
  // the line where a and b meet, at least refine_gap noise sigmas from it, fitted again.
  bool refit_sides(const Vec3& p, const std::vector<std::size_t>& nb, double band,
                   Local_surface& a, Local_surface& b) const
  {
    Vec3 d, y;
    if(!plane_line(a, b, p, d, y) || !((y - p).norm() < opt_.radius)) return false;
    // the half-plane of each surface from the line, towards its unambiguous points
    Vec3 ua = d.cross(a.n), ub = d.cross(b.n);
    double sa = 0., sb = 0.;
    std::vector<std::pair<double, double>> off(nb.size());   // |offset| from a and from b
    for(std::size_t k = 0; k < nb.size(); ++k)
    {
      const Vec3& q = pts_[nb[k]];
      const double da = std::abs(a.value(q)), db = std::abs(b.value(q));
      off[k] = std::make_pair(da, db);
      const Vec3 w = q - y;
      if(da < band && db >= band) sa += w.dot(ua);
      else if(db < band && da >= band) sb += w.dot(ub);
    }
    if(sa == 0. || sb == 0.) return false;
    if(sa < 0.) ua = -ua;
    if(sb < 0.) ub = -ub;
    const double gap = opt_.refine_gap * opt_.noise;
    std::vector<std::size_t> ia, ib;
    for(std::size_t k = 0; k < nb.size(); ++k)
    {
      Vec3 w = pts_[nb[k]] - y;
      w -= w.dot(d) * d;
      if(!(w.norm() > 0.)) continue;
      const bool on_a = w.dot(ua) > w.dot(ub);
      if((on_a ? off[k].first : off[k].second) >= band) continue;
      if(w.dot(on_a ? ua : ub) < gap) continue;
      (on_a ? ia : ib).push_back(nb[k]);
    }
    if(ia.size() < opt_.min_points || ib.size() < opt_.min_points) return false;
    Local_surface fa, fb;
    if(!refit(ia, fa) || !refit(ib, fb)) return false;
    fa.band = a.band; fa.support = ia.size();
    fb.band = b.band; fb.support = ib.size();
    a = fa;
    b = fb;
    return true;
  }

  // The fit of one side in refit_sides(). With refine_f_test > 0, the quadric replaces the plane
  // only where its three more coefficients are significant: F = ((RSS_plane - RSS_quadric) / 3) /
  // (RSS_quadric / (n - 6)) above the threshold (4: about the 1 % level). On a flat side the
  // quadric only adds variance, which a shallow edge amplifies (two planes at 135 degrees, noise
  // 0.02 d_B: mean distance 0.0050 d_B with planes, 0.0091 with quadrics, 0.0045 with the test).
  bool refit(const std::vector<std::size_t>& idx, Local_surface& s) const
  {
    const int degree = opt_.refine_degree >= 0 ? opt_.refine_degree : opt_.degree;
    if(degree < 2 || !(opt_.refine_f_test > 0.)) return fit_local_surface(pts_, idx, opt_.radius, degree, s);
    // the quadric's reference plane is the least-squares plane of the same points
    Local_surface quadric;
    if(!fit_local_surface(pts_, idx, opt_.radius, degree, quadric)) return false;
    Local_surface plane = quadric;
    plane.degree = 1;
    for(double& c : plane.c) c = 0.;
    s = plane;
    if(quadric.degree < 2 || idx.size() <= 6) return true;
    double r1 = 0., r2 = 0.;
    for(std::size_t j : idx)
    {
      const double v1 = plane.value(pts_[j]), v2 = quadric.value(pts_[j]);
      r1 += v1 * v1;
      r2 += v2 * v2;
    }
    if((r1 - r2) / 3. > opt_.refine_f_test * r2 / (double(idx.size()) - 6.)) s = quadric;
    return true;
  }

  // The line where the reference planes of a and b meet: its unit direction d and its point y
  // level with x. False when the planes are within 3 degrees of parallel (no line to speak of).
  static bool plane_line(const Local_surface& a, const Local_surface& b, const Vec3& x, Vec3& d, Vec3& y)
  {
    d = a.n.cross(b.n);
    if(!(d.norm() > 0.05)) return false;
    d.normalize();
    Eigen::Matrix3d M;
    M.row(0) = a.n.transpose();
    M.row(1) = b.n.transpose();
    M.row(2) = d.transpose();
    y = M.fullPivLu().solve(Vec3(a.n.dot(a.origin), b.n.dot(b.origin), d.dot(x)));
    return y.allFinite();
  }

  // The two half-planes of the reference planes of a and b from the line where they meet,
  // each towards its plane's origin (the fold's tangent points, the refit's centroids): the
  // line (d, y) and the in-plane directions ua, ub away from it. on_a(q) tells the half-plane
  // a point q belongs to (the one its direction from the line is closer to), and `along` its
  // distance from the line along that half-plane.
  struct Wedge
  {
    Vec3 d, y, ua, ub;
    bool build(const Local_surface& a, const Local_surface& b, const Vec3& x)
    {
      if(!plane_line(a, b, x, d, y)) return false;
      ua = d.cross(a.n);
      ub = d.cross(b.n);
      if((a.origin - y).dot(ua) < 0.) ua = -ua;
      if((b.origin - y).dot(ub) < 0.) ub = -ub;
      return true;
    }
    bool on_a(const Vec3& q, double* along = nullptr) const
    {
      Vec3 w = q - y;
      w -= w.dot(d) * d;
      const double da = w.dot(ua), db = w.dot(ub);
      if(along) *along = da > db ? da : db;
      return da > db;
    }
  };

  // the Hessian of the height field of a quadric (scaled coordinates)
  static Eigen::Matrix2d hessian(const Local_surface& s)
  {
    Eigen::Matrix2d H;
    H << 2. * s.c[3], s.c[4], s.c[4], 2. * s.c[5];
    return H;
  }

  // the eigenvalue of the Hessian of largest magnitude (scaled coordinates), and if asked its
  // eigenvector: the strongest principal curvature of the height field and its direction
  static double strongest_curvature(const Local_surface& s, Eigen::Vector2d* direction = nullptr)
  {
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es(hessian(s), direction ? Eigen::ComputeEigenvectors
                                                                                  : Eigen::EigenvaluesOnly);
    const int k = std::abs(es.eigenvalues()(1)) >= std::abs(es.eigenvalues()(0)) ? 1 : 0;
    if(direction) *direction = es.eigenvectors().col(k);
    return es.eigenvalues()(k);
  }

  // Two surfaces whose unoriented normals are closer than the feature angle
  // are still two sides of a sharp feature when they form an acute wedge:
  // their planes meet within the neighbourhood and both lie on the same side
  // of the intersection line (a shallow crease has them on opposite sides,
  // the two noise sheets of one surface do not meet nearby).
  bool is_wedge(const Local_surface& a, const std::vector<std::size_t>& ia, const Local_surface& b,
                const std::vector<std::size_t>& ib, const Vec3& x, double radius) const
  {
    Vec3 d, y;
    if(!plane_line(a, b, x, d, y) || !((y - x).norm() < radius)) return false;
    auto side = [&](const std::vector<std::size_t>& idx) {
      Vec3 w = Vec3::Zero();
      for(std::size_t j : idx) { Vec3 v = pts_[j] - y; w += v - v.dot(d) * d; }
      return w;
    };
    const Vec3 wa = side(ia), wb = side(ib);
    if(!(wa.norm() > 0) || !(wb.norm() > 0) || !(wa.dot(wb) > 0)) return false;
    // both sheets end at the line: (almost) none of their points lie beyond
    // it (on a smooth surface the line of two fits cuts through the patch)
    auto ends_at_line = [&](const std::vector<std::size_t>& idx, const Vec3& w, double band) {
      const Vec3 u = w.normalized();
      std::size_t beyond = 0;
      for(std::size_t j : idx)
        if((pts_[j] - y).dot(u) < -2. * band) ++beyond;
      return double(beyond) < 0.02 * double(idx.size());
    };
    const double band = (std::max)((std::max)(a.band, b.band), opt_.noise_floor * radius);
    return ends_at_line(ia, wa, band) && ends_at_line(ib, wb, band);
  }

  // Least quantile of squares initial fit, then forward search.
  bool find_surface(const std::vector<std::size_t>& cand, Splitmix64& rng, double radius,
                    Local_surface& best_surface, std::vector<std::size_t>& inliers) const
  {
    const std::size_t n = cand.size();
    // the initial patch grows with the neighbourhood so that it spans more than the noise
    const std::size_t k0 = (std::min)(n, (std::max)(opt_.initial_size, std::size_t(opt_.initial_fraction * double(n))));
    std::vector<double> dist(n), kth(n);
    std::vector<double> res(n);
    std::vector<std::size_t> subset;
    double best_score = std::numeric_limits<double>::infinity();
    Local_surface best;
    bool found = false;
    const std::size_t q = (std::min)(n - 1, std::size_t(opt_.quantile * double(n)));
    for(std::size_t t = 0; t < opt_.trials; ++t)
    {
      const Vec3& c = pts_[cand[rng.below(n)]];
      // the k0 nearest points of c, ties by position in cand (in that order)
      for(std::size_t j = 0; j < n; ++j) dist[j] = (pts_[cand[j]] - c).squaredNorm();
      kth = dist;
      std::nth_element(kth.begin(), kth.begin() + std::ptrdiff_t(k0 - 1), kth.end());
      const double dk = kth[k0 - 1];
      subset.clear();
      std::size_t ties = k0;
      for(std::size_t j = 0; j < n; ++j) if(dist[j] < dk) { subset.push_back(cand[j]); --ties; }
      for(std::size_t j = 0; j < n && ties > 0; ++j) if(dist[j] == dk) { subset.push_back(cand[j]); --ties; }
      Local_surface s;
      if(!fit_local_surface(pts_, subset, radius, 1, s)) continue;
      // res[q] < best_score exactly when more than q residuals are below it: select only then
      std::size_t below = 0;
      for(std::size_t j = 0; j < n; ++j)
      {
        res[j] = std::abs(s.value(pts_[cand[j]]));
        if(res[j] < best_score) ++below;
      }
      if(below <= q) continue;
      std::nth_element(res.begin(), res.begin() + q, res.end());
      if(res[q] < best_score) { best_score = res[q]; best = s; found = true; }
    }
    if(!found) return false;

    // forward search: grow the inlier set from the points closest to the best plane
    const double floor = opt_.noise_floor * radius;
    std::vector<std::pair<double, std::size_t>> r(n);
    for(std::size_t j = 0; j < n; ++j) r[j] = std::make_pair(std::abs(best.value(pts_[cand[j]])), j);
    // the q + 1 smallest (residual, index) pairs: a total order, so the same set as after a sort
    std::nth_element(r.begin(), r.begin() + std::ptrdiff_t(q), r.end());
    std::vector<std::size_t> in;
    for(std::size_t j = 0; j <= q; ++j) in.push_back(r[j].second);
    std::sort(in.begin(), in.end());   // by position in cand: by identifier
    for(std::size_t& j : in) j = cand[j];
    Local_surface s = best;
    std::vector<double> inres;
    double thr = floor;
    for(int it = 0; it < 20; ++it)
    {
      Local_surface fit;
      if(!fit_local_surface(pts_, in, radius, opt_.degree, fit)) break;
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
        thr = (std::max)((std::max)(opt_.kappa * 2. * 1.4826 * inres[inres.size() / 2], floor), opt_.noise_band * opt_.kappa * opt_.noise);
      }
      // the points within the band, at most cap of them (the smallest residuals; ties by index)
      std::size_t m = 0;
      for(std::size_t j = 0; j < n; ++j)
      {
        const double v = std::abs(s.value(pts_[cand[j]]));
        if(v <= thr) r[m++] = std::make_pair(v, j);   // ties by position in cand: by identifier
      }
      const std::size_t cap = in.size() + in.size() / 2 + 4;  // limited growth per step
      if(m > cap)
      {
        std::nth_element(r.begin(), r.begin() + std::ptrdiff_t(cap), r.begin() + std::ptrdiff_t(m));
        m = cap;
      }
      std::vector<std::size_t> next;
      next.reserve(m);
      for(std::size_t j = 0; j < m; ++j) next.push_back(r[j].second);
      std::sort(next.begin(), next.end());
      for(std::size_t& j : next) j = cand[j];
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
  std::unique_ptr<Point_search<GeomTraits>> sparse_;  // see prepare_sparse_search()
  std::vector<std::size_t> sparse_ids_;               // point index of each subset entry
  std::vector<std::size_t> sparse_rank_;              // its rank by identifier (with identifiers)
  std::shared_ptr<const std::vector<std::size_t>> id_, pos_;   // identifiers (none: the indices), inverse
  double sparse_radius_ = 0;
  std::size_t sparse_stride_ = 1;
};

} // namespace Feature_curves
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_RMLS_H
