// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: upsampling of the edge cloud (seed 3.2.2), polyline growing
// (seed 3.2.3) and completion by gap bridging, corner creation and edge
// splitting (seed 3.2.4).

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_POLYLINES_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_POLYLINES_H

#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Local_fit.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Parallel.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Point_search.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Rmls.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Feature_curves {

template <class GeomTraits>
std::vector<typename GeomTraits::Point_3> to_points(const std::vector<Vec3>& v)
{
  std::vector<typename GeomTraits::Point_3> out;
  out.reserve(v.size());
  for(const Vec3& x : v) out.emplace_back(x.x(), x.y(), x.z());
  return out;
}

/// PCA of the radius-r neighbourhood of every point of E.
template <class ConcurrencyTag, class GeomTraits>
void neighborhood_pca(const std::vector<Vec3>& E, const Point_search<GeomTraits>& search, double r,
                      std::vector<Pca_3>& pca)
{
  pca.assign(E.size(), Pca_3());
  parallel_for_index<ConcurrencyTag>(E.size(), [&](std::size_t i) {
    std::vector<std::size_t> nb;
    search.in_ball(typename GeomTraits::Point_3(E[i].x(), E[i].y(), E[i].z()), r, nb);
    if(nb.size() >= 3) pca[i] = compute_pca(E, nb);
  });
}

/// Upsampling of seed 3.2.2: adds e +- alpha s_max v0 for points whose
/// neighbourhood correlation exceeds beta. A new point is only added where
/// E has no point within alpha s_max / 2 (it fills a gap, it does not
/// thicken a dense region). Returns the number of points added.
template <class ConcurrencyTag, class GeomTraits>
std::size_t upsample_edge_cloud(std::vector<Vec3>& E, double smax, double alpha, double beta)
{
  typedef typename GeomTraits::Point_3 Point_3;
  Point_search<GeomTraits> search(to_points<GeomTraits>(E));
  std::vector<Pca_3> pca;
  neighborhood_pca<ConcurrencyTag>(E, search, smax, pca);
  std::vector<std::array<Vec3, 2>> added(E.size());
  std::vector<unsigned char> count(E.size(), 0);
  const double step = alpha * smax;
  parallel_for_index<ConcurrencyTag>(E.size(), [&](std::size_t i) {
    if(!pca[i].valid || !(pca[i].correlation() > beta)) return;
    for(int sgn = -1; sgn <= 1; sgn += 2)
    {
      Vec3 q = E[i] + double(sgn) * step * pca[i].axis[0];
      std::size_t j = search.nearest(Point_3(q.x(), q.y(), q.z()));
      if(j == search.no_index || !((E[j] - q).norm() > 0.5 * step)) continue;
      // only inside a gap: the cloud must go on beyond q (no extension past a curve end)
      std::vector<std::size_t> nb;
      search.in_ball(Point_3(q.x(), q.y(), q.z()), smax, nb);
      const Vec3 dir = double(sgn) * pca[i].axis[0];
      bool beyond = false;
      for(std::size_t k : nb)
        if((E[k] - q).dot(dir) > 0.25 * step) { beyond = true; break; }
      if(beyond) added[i][count[i]++] = q;
    }
  });
  std::size_t n0 = E.size();
  for(std::size_t i = 0; i < n0; ++i)
    for(unsigned char k = 0; k < count[i]; ++k) E.push_back(added[i][k]);
  return E.size() - n0;
}

/// Noise reduction of the edge cloud (not in the seed; used on noisy input):
/// every point whose radius-r neighbourhood in E is a line (correlation
/// above beta) moves onto the principal line of that neighbourhood, through
/// its centroid. Jacobi-style (all moves computed from the same cloud), so
/// the result does not depend on the order or the thread schedule.
template <class ConcurrencyTag, class GeomTraits>
void smooth_edge_cloud(std::vector<Vec3>& E, double r, double beta, int iterations)
{
  for(int it = 0; it < iterations; ++it)
  {
    Point_search<GeomTraits> search(to_points<GeomTraits>(E));
    std::vector<Pca_3> pca;
    neighborhood_pca<ConcurrencyTag>(E, search, r, pca);
    std::vector<Vec3> out(E);
    parallel_for_index<ConcurrencyTag>(E.size(), [&](std::size_t i) {
      if(!pca[i].valid || !(pca[i].correlation() > beta)) return;
      const Vec3 d = E[i] - pca[i].centroid;
      out[i] = pca[i].centroid + d.dot(pca[i].axis[0]) * pca[i].axis[0];
    });
    E.swap(out);
  }
}

/// Polyline growing of seed 3.2.3. When a step of `smax` fails the growth test and
/// `retry_fraction` is positive, a step of `retry_fraction * smax` is tried before the
/// polyline ends (not in the seed: on a circular edge of radius r, a step of `smax` turns by
/// about `smax / r`, and joint's rim of radius 2 `smax` stopped halfway).
template <class ConcurrencyTag, class GeomTraits>
std::vector<std::vector<Vec3>> grow_polylines(const std::vector<Vec3>& E, double smax, double growth_angle_deg,
                                              std::size_t min_vertices, double retry_fraction = 0.)
{
  typedef typename GeomTraits::Point_3 Point_3;
  std::vector<std::vector<Vec3>> result;
  if(E.size() < 2) return result;
  Point_search<GeomTraits> search(to_points<GeomTraits>(E));
  std::vector<Pca_3> pca;
  neighborhood_pca<ConcurrencyTag>(E, search, smax, pca);
  std::vector<std::size_t> queue(E.size());
  std::iota(queue.begin(), queue.end(), 0);
  std::stable_sort(queue.begin(), queue.end(), [&](std::size_t a, std::size_t b) {
    return pca[a].correlation() > pca[b].correlation();
  });
  const double cos_growth = std::cos(growth_angle_deg * 3.14159265358979323846 / 180.);
  std::vector<unsigned char> removed(E.size(), 0);
  std::vector<std::size_t> nb;
  auto ball = [&](const Vec3& c, double r) { search.in_ball(Point_3(c.x(), c.y(), c.z()), r, nb); };

  // one growth step of length at most rs from c along vg: false when the points ahead turn
  // away by more than the growth angle
  auto step_once = [&](Vec3& c, Vec3& vg, double rs) {
    ball(c, rs);
    Vec3 vc = Vec3::Zero();
    double tmax = 0;
    bool any = false;
    for(std::size_t j : nb)
    {
      if(removed[j]) continue;
      Vec3 d = E[j] - c;
      double t = d.dot(vg);
      if(t <= 1e-9 * rs) continue;
      any = true;
      vc += std::exp(-t * t / (rs * rs)) * d / d.norm();
      tmax = (std::max)(tmax, t);
    }
    if(!any || !(vc.norm() > 0)) return false;
    vc.normalize();
    if(vc.dot(vg) < cos_growth) return false;
    for(std::size_t j : nb)
      if((E[j] - c).dot(vg) >= 0) removed[j] = 1;
    double step = (std::min)(rs, tmax);
    if(step < 0.05 * rs) return false;
    c = c + step * vc;
    // lateral re-centring: move the new vertex across the growth direction
    // to the centroid of the edge points around it (reduces drift)
    ball(c, 0.5 * rs);
    if(nb.size() >= 3)
    {
      Vec3 m = Vec3::Zero();
      for(std::size_t j : nb) m += E[j];
      m /= double(nb.size());
      Vec3 d = m - c;
      c += d - d.dot(vc) * vc;
    }
    vg = (vg + vc).normalized();
    return true;
  };
  auto grow = [&](Vec3 c, Vec3 vg, std::vector<Vec3>& out) {
    for(std::size_t steps = 0; steps <= E.size(); ++steps)
    {
      if(!step_once(c, vg, smax) && !(retry_fraction > 0. && step_once(c, vg, retry_fraction * smax))) break;
      out.push_back(c);
    }
  };

  for(std::size_t seed : queue)
  {
    if(removed[seed] || !pca[seed].valid) continue;
    const Vec3 v0 = pca[seed].axis[0];
    std::vector<Vec3> fwd, bwd;
    grow(E[seed], v0, fwd);
    grow(E[seed], -v0, bwd);
    std::vector<Vec3> poly(bwd.rbegin(), bwd.rend());
    poly.push_back(E[seed]);
    poly.insert(poly.end(), fwd.begin(), fwd.end());
    for(const Vec3& v : poly)
    {
      ball(v, smax);
      for(std::size_t j : nb) removed[j] = 1;
    }
    removed[seed] = 1;
    if(poly.size() >= min_vertices) result.push_back(poly);
  }
  return result;
}

/// Rounding filter of grown polylines (not in the seed; used on noisy input): `search` holds the
/// edge cloud E, and `rounding[j]` is the rounding of the edge measured where the edge point
/// E[j] was projected (`Rmls_engine::rounding()`, NaN when not measured; E's points beyond
/// `rounding`, the upsampled ones, have none). A polyline is dropped when the mean rounding of
/// the distinct edge points within s_max of its vertices exceeds `max_rounding`, over at least
/// `min_samples` of them: along a rounded edge (a fillet whose radius is close to R) the arc
/// cuts the corner of the two planes fitted to it. Returns the number dropped.
template <class GeomTraits>
std::size_t filter_rounded(std::vector<std::vector<Vec3>>& polys, const Point_search<GeomTraits>& search,
                           const std::vector<double>& rounding, double smax, double max_rounding,
                           std::size_t min_samples = 10)
{
  typedef typename GeomTraits::Point_3 Point_3;
  const std::size_t n = (std::min)(search.size(), rounding.size());
  if(polys.empty() || n == 0) return 0;
  std::vector<std::vector<Vec3>> kept;
  std::vector<std::size_t> nb, touched;
  std::vector<unsigned char> seen(n, 0);
  for(std::vector<Vec3>& pl : polys)
  {
    double sum = 0.;
    std::size_t count = 0;
    touched.clear();
    for(const Vec3& v : pl)
    {
      search.in_ball(Point_3(v.x(), v.y(), v.z()), smax, nb);
      for(std::size_t j : nb)
        if(j < n && !seen[j])
        {
          seen[j] = 1;
          touched.push_back(j);
          if(std::isfinite(rounding[j])) { sum += rounding[j]; ++count; }
        }
    }
    for(std::size_t j : touched) seen[j] = 0;
    if(count >= min_samples && sum / double(count) > max_rounding) continue;
    kept.push_back(std::move(pl));
  }
  const std::size_t dropped = polys.size() - kept.size();
  polys.swap(kept);
  return dropped;
}

/// Support filter of grown polylines (not in the seed; used on noisy input):
/// the support of a vertex is the number of points of E within s_max / 2 of
/// it. With `ref` the median support over all vertices, end vertices whose
/// support is below `fraction * ref` are trimmed, and polylines left with
/// fewer than `min_vertices` vertices or a mean support below `fraction *
/// ref` are dropped: a polyline grown through the scattered noise of the
/// edge cloud is as densely sampled as one along a feature, but it gathers
/// far fewer points. `search` holds E. Returns the number of polylines dropped.
template <class GeomTraits>
std::size_t filter_by_support(std::vector<std::vector<Vec3>>& polys, const Point_search<GeomTraits>& search,
                              double smax, double fraction, std::size_t min_vertices)
{
  typedef typename GeomTraits::Point_3 Point_3;
  if(polys.empty() || search.size() == 0 || !(fraction > 0)) return 0;
  std::vector<std::vector<double>> support(polys.size());
  std::vector<double> all;
  std::vector<std::size_t> nb;
  for(std::size_t i = 0; i < polys.size(); ++i)
    for(const Vec3& v : polys[i])
    {
      search.in_ball(Point_3(v.x(), v.y(), v.z()), 0.5 * smax, nb);
      support[i].push_back(double(nb.size()));
      all.push_back(double(nb.size()));
    }
  std::nth_element(all.begin(), all.begin() + std::ptrdiff_t(all.size() / 2), all.end());
  const double low = fraction * all[all.size() / 2];
  std::vector<std::vector<Vec3>> kept;
  for(std::size_t i = 0; i < polys.size(); ++i)
  {
    std::size_t a = 0, b = polys[i].size();
    while(a < b && support[i][a] < low) ++a;
    while(b > a && support[i][b - 1] < low) --b;
    if(b - a < min_vertices) continue;
    double mean = 0;
    for(std::size_t k = a; k < b; ++k) mean += support[i][k];
    mean /= double(b - a);
    if(mean < low) continue;
    kept.push_back(std::vector<Vec3>(polys[i].begin() + std::ptrdiff_t(a), polys[i].begin() + std::ptrdiff_t(b)));
  }
  const std::size_t dropped = polys.size() - kept.size();
  polys.swap(kept);
  return dropped;
}

/// A polyline of the feature graph; `node[k]` is the corner index at its
/// start (k = 0) or end (k = 1), or -1 for a free end.
struct Feature_polyline
{
  std::vector<Vec3> pts;
  int node[2] = {-1, -1};
  bool closed = false;
  double length() const
  {
    double l = 0;
    for(std::size_t i = 1; i < pts.size(); ++i) l += (pts[i] - pts[i - 1]).norm();
    return l;
  }
};

/// Outward unit tangent at an end, from the cubic interpolating the last
/// four vertices (chord-length parameters), as in seed 3.2.4.
inline Vec3 end_tangent(const std::vector<Vec3>& pts, int end)
{
  const std::size_t n = pts.size();
  const std::size_t k = (std::min)(n, std::size_t(4));
  std::vector<Vec3> P(k);
  for(std::size_t i = 0; i < k; ++i)
    P[i] = (end == 1) ? pts[n - k + i] : pts[k - 1 - i];   // P[k-1] is the end point
  Vec3 chord = P[k - 1] - P[0];
  if(k < 3) return chord.normalized();
  std::vector<double> t(k, 0.);
  for(std::size_t i = 1; i < k; ++i) t[i] = t[i - 1] + (std::max)(1e-12, (P[i] - P[i - 1]).norm());
  const double x = t[k - 1];
  Vec3 d = Vec3::Zero();
  for(std::size_t j = 0; j < k; ++j)
  {
    double lj = 0;   // L_j'(x)
    for(std::size_t m = 0; m < k; ++m)
    {
      if(m == j) continue;
      double prod = 1. / (t[j] - t[m]);
      for(std::size_t l = 0; l < k; ++l)
        if(l != j && l != m) prod *= (x - t[l]) / (t[j] - t[l]);
      lj += prod;
    }
    d += lj * P[j];
  }
  if(!(d.norm() > 0) || !d.allFinite() || d.normalized().dot(chord.normalized()) < 0.5)
    return chord.normalized();
  return d.normalized();
}

/// the unit direction from the first polyline vertex at arc length `length` or more from
/// the end `end` (0: front, 1: back) towards that end (the last vertex if the polyline is shorter)
inline Vec3 end_chord(const std::vector<Vec3>& pts, int end, double length)
{
  const std::size_t n = pts.size();
  auto at = [&](std::size_t k) -> const Vec3& { return end == 1 ? pts[n - 1 - k] : pts[k]; };
  double l = 0;
  std::size_t k = 1;
  for(; k + 1 < n; ++k)
  {
    l += (at(k) - at(k - 1)).norm();
    if(l >= length) break;
  }
  const Vec3 d = at(0) - at((std::min)(k, n - 1));
  return d.norm() > 0 ? Vec3(d.normalized()) : d;
}

/// the distance of x to the segment from a to a + d; `t` receives the parameter in [0, 1] of
/// the closest point
inline double segment_distance(const Vec3& x, const Vec3& a, const Vec3& d, double& t)
{
  const double l2 = d.squaredNorm();
  t = l2 > 0 ? (std::min)(1., (std::max)(0., (x - a).dot(d) / l2)) : 0.;
  return (a + t * d - x).norm();
}

/// The point closest (least squares) to a set of lines (point, unit direction).
inline bool closest_to_lines(const std::vector<Vec3>& p, const std::vector<Vec3>& t, Vec3& x)
{
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Vec3 b = Vec3::Zero();
  for(std::size_t i = 0; i < p.size(); ++i)
  {
    Eigen::Matrix3d M = Eigen::Matrix3d::Identity() - t[i] * t[i].transpose();
    A += M;
    b += M * p[i];
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(A);
  if(es.eigenvalues()(0) < 1e-3 * es.eigenvalues()(2)) return false;  // (nearly) parallel lines
  x = A.ldlt().solve(b);
  return x.allFinite();
}

/// Joins polyline j (i != j) to polyline i where the end ei of i meets the end ej of j: i
/// runs to that end, then along j; j is erased. `shared`: the two ends are the same point (a
/// corner), kept once; otherwise the gap between them becomes a segment.
inline void join_polylines(std::vector<Feature_polyline>& polys, std::size_t i, int ei, std::size_t j, int ej,
                           bool shared)
{
  Feature_polyline& a = polys[i];
  Feature_polyline& b = polys[j];
  if(ei == 0) { std::reverse(a.pts.begin(), a.pts.end()); std::swap(a.node[0], a.node[1]); }
  if(ej == 1) { std::reverse(b.pts.begin(), b.pts.end()); std::swap(b.node[0], b.node[1]); }
  a.pts.insert(a.pts.end(), b.pts.begin() + (shared ? 1 : 0), b.pts.end());
  a.node[1] = b.node[1];
  polys.erase(polys.begin() + std::ptrdiff_t(j));
}

struct Completion_stats
{
  std::size_t gaps = 0, corners = 0, splits = 0, darts = 0, merged_corners = 0, dropped = 0, joined = 0, duplicates = 0;
};

/// ends[c]: the (polyline, end) pairs of the open polylines that end at corner c (end 0: front)
inline std::vector<std::vector<std::pair<std::size_t, int>>> corner_ends(const std::vector<Feature_polyline>& polys,
                                                                         std::size_t n_corners)
{
  std::vector<std::vector<std::pair<std::size_t, int>>> ends(n_corners);
  for(std::size_t i = 0; i < polys.size(); ++i)
    if(!polys[i].closed && polys[i].pts.size() >= 2)
      for(int e = 0; e < 2; ++e)
        if(polys[i].node[e] >= 0) ends[std::size_t(polys[i].node[e])].push_back(std::make_pair(i, e));
  return ends;
}

/// The end of the completion (also run again after polylines were dropped): joins the two
/// polylines at every corner where exactly two ends meet and continue each other, drops the
/// corners no polyline uses and counts the free ends (`stats.darts`, recounted).
inline void finish_corners(std::vector<Feature_polyline>& polys, std::vector<Vec3>& corners, double smax,
                           double growth_angle_deg, Completion_stats& stats)
{
  const double cos_oppose = std::cos(growth_angle_deg * 3.14159265358979323846 / 180.);
  stats.darts = 0;
  // a corner where exactly two ends meet, continuing each other within the growth angle, is
  // no corner: an edge split or a corner created beside the true one cut a curve in two
  // (noisy cube: a split 0.1 from a cube corner left a 13th curve). Join the two polylines
  // there (both ends of one polyline: a closed curve).
  for(bool changed = true; changed;)
  {
    changed = false;
    const auto ends = corner_ends(polys, corners.size());
    for(std::size_t c = 0; c < corners.size() && !changed; ++c)
    {
      if(ends[c].size() != 2) continue;
      const std::size_t i = ends[c][0].first, j = ends[c][1].first;
      const int ei = ends[c][0].second, ej = ends[c][1].second;
      const Vec3 ti = end_tangent(polys[i].pts, ei), tj = end_tangent(polys[j].pts, ej);
      // the end tangents follow the noise of the last vertices: the chords over 3 s_max
      // decide as well (noisy two planes at 135 degrees: a 44 degree kink between end
      // tangents, 10 degrees between the chords)
      const Vec3 ci = end_chord(polys[i].pts, ei, 3. * smax), cj = end_chord(polys[j].pts, ej, 3. * smax);
      if(!(-ti.dot(tj) >= cos_oppose) && !(-ci.dot(cj) >= cos_oppose)) continue;
      if(i == j)
      {
        polys[i].closed = true;
        polys[i].node[0] = polys[i].node[1] = -1;
      }
      else
        join_polylines(polys, i, ei, j, ej, true);
      ++stats.joined;
      changed = true;
    }
  }
  // drop the corners no polyline uses any more, renumbering the others
  {
    std::vector<int> used(corners.size(), 0), index(corners.size(), -1);
    for(const Feature_polyline& f : polys)
      for(int e = 0; e < 2; ++e)
        if(f.node[e] >= 0) used[std::size_t(f.node[e])] = 1;
    std::vector<Vec3> kept;
    for(std::size_t c = 0; c < corners.size(); ++c)
      if(used[c]) { index[c] = int(kept.size()); kept.push_back(corners[c]); }
    for(Feature_polyline& f : polys)
      for(int e = 0; e < 2; ++e)
        if(f.node[e] >= 0) f.node[e] = index[std::size_t(f.node[e])];
    corners.swap(kept);
  }
  for(const Feature_polyline& f : polys)   // free ends left: dissipating features (darts)
    if(!f.closed)
      for(int e = 0; e < 2; ++e)
        if(f.node[e] < 0) ++stats.darts;
}

/// Two corners created for one junction and joined by a polyline shorter than `smax / 2` merge
/// at their midpoint (the polyline is dropped, the ends of the others follow); of two polylines
/// between the same two corners, one within `duplicate_distance` (default `smax`) of the other
/// everywhere, the one with fewer
/// vertices is dropped. Run at the end of the completion, and on noisy input again after the
/// corner refinement, which can bring two corners together (then followed by finish_corners()).
/// Returns the number of polylines dropped.
inline std::size_t merge_tiny_and_duplicate_polylines(std::vector<Feature_polyline>& polys, std::vector<Vec3>& corners,
                                                      double smax, Completion_stats& stats, double duplicate_distance = -1.)
{
  if(duplicate_distance < 0.) duplicate_distance = smax;
  const std::size_t before = polys.size();
  // two corners created for one junction are joined by a tiny polyline:
  // merge them (at their midpoint) and drop the polyline
  for(bool changed = true; changed;)
  {
    changed = false;
    for(std::size_t i = 0; i < polys.size() && !changed; ++i)
    {
      const Feature_polyline& f = polys[i];
      const int a = f.node[0], b = f.node[1];
      if(f.closed || a < 0 || b < 0 || a == b || !(f.length() < 0.5 * smax)) continue;
      const Vec3 m = 0.5 * (corners[std::size_t(a)] + corners[std::size_t(b)]);
      corners[std::size_t(a)] = m;
      polys.erase(polys.begin() + std::ptrdiff_t(i));
      for(Feature_polyline& g : polys)
        for(int e = 0; e < 2; ++e)
          if(g.node[e] == a || g.node[e] == b)
          {
            g.node[e] = a;
            (e == 0 ? g.pts.front() : g.pts.back()) = m;
          }
      ++stats.merged_corners;
      changed = true;
    }
  }
  // two polylines between the same two corners, one within s_max of the other everywhere,
  // are one curve: two ends that each split the other polyline across a gap (noisy two
  // planes at 135 degrees: a double link of two corners cut the crease into 4 curves).
  // Keep the one with more vertices
  auto distance_to = [](const Vec3& x, const std::vector<Vec3>& pl) {
    double best = std::numeric_limits<double>::infinity(), t;
    for(std::size_t k = 0; k + 1 < pl.size(); ++k)
      best = (std::min)(best, segment_distance(x, pl[k], pl[k + 1] - pl[k], t));
    return best;
  };
  for(bool changed = true; changed;)
  {
    changed = false;
    for(std::size_t i = 0; i < polys.size() && !changed; ++i)
      for(std::size_t j = 0; j < polys.size() && !changed; ++j)
      {
        const Feature_polyline& A = polys[i];
        const Feature_polyline& B = polys[j];
        if(i == j || A.closed || B.closed || A.node[0] < 0 || A.node[1] < 0 || A.node[0] == A.node[1]) continue;
        const bool same = (B.node[0] == A.node[0] && B.node[1] == A.node[1]) ||
                          (B.node[0] == A.node[1] && B.node[1] == A.node[0]);
        // drop B, the one with fewer vertices (the later one on a tie)
        if(!same || B.pts.size() > A.pts.size() || (B.pts.size() == A.pts.size() && j < i)) continue;
        bool close = true;
        for(const Vec3& x : B.pts)
          if(!(distance_to(x, A.pts) <= duplicate_distance)) { close = false; break; }
        if(!close) continue;
        polys.erase(polys.begin() + std::ptrdiff_t(j));
        ++stats.duplicates;
        changed = true;
      }
  }
  return before - polys.size();
}

/// Completion of seed 3.2.4. `corner_of(x, c)` projects x onto the
/// intersection of three RMLS surfaces and returns false when it cannot.
template <class CornerFunction>
Completion_stats complete_polylines(std::vector<Feature_polyline>& polys, std::vector<Vec3>& corners,
                                    double smax, double aperture_deg, double range, double growth_angle_deg,
                                    const CornerFunction& corner_of)
{
  Completion_stats stats;
  const double pi = 3.14159265358979323846;
  const double cos_aperture = std::cos(aperture_deg * pi / 180.);
  const double cos_oppose = std::cos(growth_angle_deg * pi / 180.);
  const int steps = 6;
  auto in_cone = [&](const Vec3& p, const Vec3& t, const Vec3& q, double r) {
    Vec3 d = q - p;
    double l = d.norm();
    if(l > r) return false;
    if(l < 1e-12 * smax) return true;
    return d.dot(t) / l >= cos_aperture;
  };
  auto end_point = [&](const Feature_polyline& f, int e) -> const Vec3& { return e == 0 ? f.pts.front() : f.pts.back(); };

  // ---- pass 1: gap bridging (merge two free ends facing each other)
  for(bool changed = true; changed;)
  {
    changed = false;
    for(std::size_t i = 0; i < polys.size() && !changed; ++i)
      for(int ei = 0; ei < 2 && !changed; ++ei)
      {
        Feature_polyline& A = polys[i];
        if(A.closed || A.node[ei] >= 0 || A.pts.size() < 2) continue;
        const Vec3 p = end_point(A, ei), t = end_tangent(A.pts, ei);
        for(int s = 1; s <= steps && !changed; ++s)
        {
          const double r = range * smax * double(s) / double(steps);
          double best = r;
          std::size_t bj = 0;
          int be = -1;
          for(std::size_t j = 0; j < polys.size(); ++j)
            for(int ej = 0; ej < 2; ++ej)
            {
              const Feature_polyline& B = polys[j];
              if(B.closed || B.node[ej] >= 0 || B.pts.size() < 2) continue;
              if(j == i && (ej == ei || A.pts.size() < 4)) continue;
              const Vec3& q = end_point(B, ej);
              if(!in_cone(p, t, q, r)) continue;
              if(t.dot(end_tangent(B.pts, ej)) > -cos_oppose) continue;
              double d = (q - p).norm();
              if(d <= best) { best = d; bj = j; be = ej; }
            }
          if(be < 0) continue;
          if(bj == i)
          {
            A.pts.push_back(A.pts.front());
            A.closed = true;
          }
          else
            join_polylines(polys, i, ei, bj, be, false);
          ++stats.gaps;
          changed = true;
        }
      }
  }

  // ---- pass 2: corners (several ends meeting) and splits (an end hitting a polyline)
  auto connect = [&](std::size_t i, int e, int node) {
    Feature_polyline& f = polys[i];
    if(e == 0) f.pts.insert(f.pts.begin(), corners[std::size_t(node)]);
    else f.pts.push_back(corners[std::size_t(node)]);
    f.node[e] = node;
  };
  for(std::size_t i = 0; i < polys.size(); ++i)
    for(int ei = 0; ei < 2; ++ei)
    {
      if(polys[i].closed || polys[i].node[ei] >= 0 || polys[i].pts.size() < 2) continue;
      const Vec3 p = end_point(polys[i], ei), t = end_tangent(polys[i].pts, ei);
      bool done = false;
      for(int s = 1; s <= steps && !done; ++s)
      {
        const double r = range * smax * double(s) / double(steps);
        // (a) an existing corner
        int bn = -1;
        double bd = r;
        for(std::size_t c = 0; c < corners.size(); ++c)
          if((corners[c] - p).dot(t) >= 0 && (corners[c] - p).norm() <= bd) { bd = (corners[c] - p).norm(); bn = int(c); }
        if(bn >= 0) { connect(i, ei, bn); ++stats.corners; done = true; break; }
        // (b) free ends of other polylines converging to the same place
        std::vector<std::pair<std::size_t, int>> group;
        for(std::size_t j = 0; j < polys.size(); ++j)
        {
          if(j == i) continue;
          int pick = -1;
          double pd = r;
          for(int ej = 0; ej < 2; ++ej)
          {
            const Feature_polyline& B = polys[j];
            if(B.closed || B.node[ej] >= 0 || B.pts.size() < 2) continue;
            const Vec3& q = end_point(B, ej);
            if(!in_cone(p, t, q, r)) continue;
            if(end_tangent(B.pts, ej).dot(p - q) < 0) continue;   // not converging
            if((q - p).norm() <= pd) { pd = (q - p).norm(); pick = ej; }
          }
          if(pick >= 0) group.push_back(std::make_pair(j, pick));
        }
        if(!group.empty())
        {
          group.insert(group.begin(), std::make_pair(i, ei));
          std::vector<Vec3> lp, lt;
          Vec3 centroid = Vec3::Zero();
          for(const auto& g : group)
          {
            lp.push_back(end_point(polys[g.first], g.second));
            lt.push_back(end_tangent(polys[g.first].pts, g.second));
            centroid += lp.back();
          }
          centroid /= double(group.size());
          Vec3 c;
          bool ok = corner_of(centroid, c) && (c - centroid).norm() <= 2 * r;
          if(!ok) ok = closest_to_lines(lp, lt, c) && (c - centroid).norm() <= 2 * r;
          if(!ok) c = centroid;
          corners.push_back(c);
          for(const auto& g : group) connect(g.first, g.second, int(corners.size()) - 1);
          ++stats.corners;
          done = true;
          break;
        }
        // (c) an interior vertex of another polyline: split it there
        std::size_t bj = 0, bk = 0;
        bool found = false;
        bd = r;
        for(std::size_t j = 0; j < polys.size(); ++j)
        {
          if(j == i) continue;
          const Feature_polyline& B = polys[j];
          for(std::size_t k = 1; k + 1 < B.pts.size(); ++k)
            if(in_cone(p, t, B.pts[k], r) && (B.pts[k] - p).norm() <= bd)
            { bd = (B.pts[k] - p).norm(); bj = j; bk = k; found = true; }
        }
        // an end that converges to this one (this end is in its cone) and is nearer than the
        // split point: leave this end to the corner that one makes. An end that stops at a
        // corner has the other ends beside it, outside its cone, and split a polyline beyond
        // (fandisk, 100000 points, no noise: a curve of 0.031 d_B between a corner and an
        // edge that has none, 0.012 d_B off the truth)
        for(std::size_t j = 0; j < polys.size() && found; ++j)
        {
          const Feature_polyline& B = polys[j];
          if(j == i || B.closed || B.pts.size() < 2) continue;
          for(int ej = 0; ej < 2 && found; ++ej)
          {
            if(B.node[ej] >= 0) continue;
            const Vec3& q = end_point(B, ej);
            if((q - p).norm() < bd && in_cone(q, end_tangent(B.pts, ej), p, bd)) found = false;
          }
        }
        if(found)
        {
          Vec3 v = polys[bj].pts[bk];
          Vec3 c;
          if(!(corner_of(0.5 * (p + v), c) && (c - v).norm() <= r)) c = v;
          corners.push_back(c);
          const int node = int(corners.size()) - 1;
          Feature_polyline B = polys[bj];
          if(B.closed)
          {
            Feature_polyline o;
            o.pts.push_back(c);
            for(std::size_t k = bk + 1; k + 1 < B.pts.size(); ++k) o.pts.push_back(B.pts[k]);
            for(std::size_t k = 0; k < bk; ++k) o.pts.push_back(B.pts[k]);
            o.pts.push_back(c);
            o.node[0] = o.node[1] = node;
            polys[bj] = o;
          }
          else
          {
            Feature_polyline b1, b2;
            b1.pts.assign(B.pts.begin(), B.pts.begin() + std::ptrdiff_t(bk));
            b1.pts.push_back(c);
            b1.node[0] = B.node[0];
            b1.node[1] = node;
            b2.pts.push_back(c);
            b2.pts.insert(b2.pts.end(), B.pts.begin() + std::ptrdiff_t(bk) + 1, B.pts.end());
            b2.node[0] = node;
            b2.node[1] = B.node[1];
            polys[bj] = b1;
            polys.push_back(b2);
          }
          connect(i, ei, node);
          ++stats.splits;
          done = true;
          break;
        }
      }
    }
  merge_tiny_and_duplicate_polylines(polys, corners, smax, stats);
  finish_corners(polys, corners, smax, growth_angle_deg, stats);
  return stats;
}

/// Corner refinement (not in the seed; used on noisy input). Near a corner the RMLS surfaces
/// of the noisy path mix three sheets: the edge points and the polyline ends bend away from
/// the curves over about R/2, and the corners made from the end tangents, the three-surface
/// projection or a split vertex carry that bias (fandisk, 100000 points, noise 0.02 d_B: the
/// corners 0.004-0.064 d_B from the true ones, median 0.016). Every corner moves to the point
/// closest (least squares) to the principal lines of its polylines, fitted to the vertices at
/// arc length `skip` to `skip + length` from it (the first half of a polyline between two
/// corners at most, the window shrinking with it), when that point is within `max_move` of
/// it; the ends of the polylines follow. Returns the number of corners moved.
inline std::size_t refine_corners(std::vector<Feature_polyline>& polys, std::vector<Vec3>& corners, double skip,
                                  double length, double max_move)
{
  const auto ends = corner_ends(polys, corners.size());
  // arc[k]: the arc length from the end e to the k-th vertex from it
  auto arc_from = [](const Feature_polyline& f, int e, std::vector<double>& arc) {
    const std::size_t n = f.pts.size();
    arc.assign(n, 0.);
    for(std::size_t k = 1; k < n; ++k)
      arc[k] = arc[k - 1] + (f.pts[e == 0 ? k : n - 1 - k] - f.pts[e == 0 ? k - 1 : n - k]).norm();
  };
  // the fitting window [s0, s1] of the end e: at most the first half of a polyline between two corners
  auto window = [&](const Feature_polyline& f, int e, const std::vector<double>& arc, double& s0, double& s1) {
    s1 = (std::min)(skip + length, f.node[1 - e] >= 0 ? 0.5 * arc.back() : arc.back());
    s0 = (std::min)(skip, 0.5 * s1);
  };
  // (corner, new position): all computed from the polylines before any end moves
  std::vector<std::pair<std::size_t, Vec3>> moves;
  std::vector<double> arc;
  for(std::size_t c = 0; c < corners.size(); ++c)
  {
    std::vector<Vec3> lp, lt;
    for(const auto& g : ends[c])
    {
      const Feature_polyline& f = polys[g.first];
      const std::size_t n = f.pts.size();
      arc_from(f, g.second, arc);
      double s0, s1;
      window(f, g.second, arc, s0, s1);
      std::vector<std::size_t> idx;
      for(std::size_t k = 1; k < n; ++k)
        if(arc[k] >= s0 && arc[k] <= s1) idx.push_back(g.second == 0 ? k : n - 1 - k);
      if(idx.size() < 2) continue;
      const Pca_3 pca = compute_pca(f.pts, idx);
      if(!pca.valid) continue;
      lp.push_back(pca.centroid);
      lt.push_back(pca.axis[0]);
    }
    Vec3 x;
    if(lp.size() < 2 || !closest_to_lines(lp, lt, x) || !((x - corners[c]).norm() <= max_move)) continue;
    moves.push_back(std::make_pair(c, x));
  }
  for(const auto& m : moves)
  {
    for(const auto& g : ends[m.first])
    {
      Feature_polyline& f = polys[g.first];
      (g.second == 0 ? f.pts.front() : f.pts.back()) = m.second;
    }
    corners[m.first] = m.second;
  }
  return moves.size();
}

/// Drops the open polylines with two free ends shorter than `free_length` and those with one
/// free end (spurs from a corner) shorter than `spur_length` (0: none), then tidies the corners
/// they leave (finish_corners()). Returns the number dropped (also added to `stats.dropped`).
inline std::size_t drop_short_polylines(std::vector<Feature_polyline>& polys, std::vector<Vec3>& corners,
                                        double free_length, double spur_length, double smax,
                                        double growth_angle_deg, Completion_stats& stats)
{
  std::vector<Feature_polyline> kept;
  for(const Feature_polyline& f : polys)
  {
    const int free_ends = (f.node[0] < 0 ? 1 : 0) + (f.node[1] < 0 ? 1 : 0);
    const double bound = f.closed ? 0. : free_ends == 2 ? free_length : free_ends == 1 ? spur_length : 0.;
    if(f.length() < bound) ++stats.dropped;
    else kept.push_back(f);
  }
  const std::size_t dropped = polys.size() - kept.size();
  if(dropped > 0)
  {
    polys.swap(kept);
    finish_corners(polys, corners, smax, growth_angle_deg, stats);
  }
  return dropped;
}

} // namespace Feature_curves
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_POLYLINES_H
