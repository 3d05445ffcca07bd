// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Internal: feature-preserving denoising of a noisy point cloud before the
// feature extraction (not in the seed; see the user manual, "Noisy Input").
// A bilateral filter on points with unoriented normals, in the spirit of the
// edge-aware resampling of Huang et al. 2013 (CGAL's
// `bilateral_smooth_point_set()`): every point moves along its filtered
// normal to the weighted mean of its neighbours' tangent planes, the weights
// a Gaussian of the distance times a Gaussian of the normal deviation, so
// that a point near a sharp edge follows the neighbours of its own side.
// Neighbourhoods are balls of the original positions, thinned to a cap
// (every k-th point by index), and every iteration reads the previous one
// only: the result does not depend on the concurrency tag.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_DENOISE_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_DENOISE_H

#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Local_fit.h>
#include <CGAL/Quad_mesh_processing/internal/Feature_curves/Parallel.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Feature_curves {

struct Denoise_options
{
  double radius = 1.;              // neighbourhood radius r (the distance weight is exp(-4 d^2 / r^2))
  unsigned int iterations = 2;     // filter passes (each also filters the normals)
  double sharpness_angle = 30.;    // normal deviation scale, degrees
};

/// Denoises `pts` in place. `neighbors(i, out)` gives the (thinned) neighbourhood of point i,
/// as indices into `pts`, computed on the original positions. Normals start as the smallest
/// PCA axis of the neighbourhood. Returns false (pts unchanged) when the options are invalid.
template <class ConcurrencyTag, class NeighborFunction>
bool bilateral_denoise(std::vector<Vec3>& pts, const NeighborFunction& neighbors, const Denoise_options& opt)
{
  const std::size_t n = pts.size();
  if(n == 0 || !(opt.radius > 0) || !(opt.sharpness_angle > 0 && opt.sharpness_angle < 90)) return false;
  const double r2 = opt.radius * opt.radius;
  const double c = 1. - std::cos(opt.sharpness_angle * 3.14159265358979323846 / 180.);
  const double bandwidth = c * c;
  std::vector<Vec3> normal(n, Vec3::Zero());
  parallel_for_index<ConcurrencyTag>(n, [&](std::size_t i) {
    std::vector<std::size_t> nb;
    neighbors(i, nb);
    if(nb.size() < 3) return;
    const Pca_3 pca = compute_pca(pts, nb);
    if(pca.valid) normal[i] = pca.axis[2];
  });
  std::vector<Vec3> next_p(n), next_n(n);
  for(unsigned int it = 0; it < opt.iterations; ++it)
  {
    parallel_for_index<ConcurrencyTag>(n, [&](std::size_t i) {
      next_p[i] = pts[i];
      next_n[i] = normal[i];
      const Vec3& ni = normal[i];
      if(ni.squaredNorm() == 0.) return;
      std::vector<std::size_t> nb;
      neighbors(i, nb);
      double wsum = 0., dsum = 0.;
      Vec3 nsum = Vec3::Zero();
      for(std::size_t j : nb)
      {
        const Vec3 d = pts[i] - pts[j];
        const double d2 = d.squaredNorm();
        if(!(d2 < r2)) continue;
        Vec3 nj = normal[j];
        if(nj.squaredNorm() == 0.) continue;
        const double cosine = ni.dot(nj);
        if(cosine < 0.) nj = -nj;   // unoriented normals: the side of ni
        const double dev = 1. - std::abs(cosine);
        const double w = std::exp(-4. * d2 / r2) * std::exp(-dev * dev / bandwidth);
        wsum += w;
        dsum += w * d.dot(nj);
        nsum += w * nj;
      }
      if(!(wsum > 0.)) return;
      const double len = nsum.norm();
      if(!(len > 0.)) return;
      const Vec3 un = nsum / len;
      const Vec3 p = pts[i] - un * (dsum / wsum);
      if(!p.allFinite()) return;
      next_p[i] = p;
      next_n[i] = un;
    });
    pts.swap(next_p);
    normal.swap(next_n);
  }
  return true;
}

/// Marks the points at a free border of the cloud (a scan's border, not a feature): the
/// neighbourhood `neighbors(i, out)` of point i is flat (smallest PCA eigenvalue below
/// `max_flatness` times the middle one) and, projected to its PCA plane, leaves an angular gap
/// of more than `gap_deg` around the point. In the interior of a surface, and on a sharp edge or
/// a corner of a closed surface, the neighbours surround the point in that plane; the flatness
/// test keeps out the tips of thin parts, whose neighbours on both faces project to one side
/// (fandisk at 0.01 and 0.02 d_B, 100000 points, 48 neighbours: 11 to 21 points without it,
/// none with it). Returns one flag per point.
template <class ConcurrencyTag, class NeighborFunction>
std::vector<unsigned char> border_points(const std::vector<Vec3>& pts, const NeighborFunction& neighbors,
                                         double gap_deg = 120., double max_flatness = 0.3)
{
  const std::size_t n = pts.size();
  std::vector<unsigned char> border(n, 0);
  const double gap = gap_deg * 3.14159265358979323846 / 180.;
  parallel_for_index<ConcurrencyTag>(n, [&](std::size_t i) {
    std::vector<std::size_t> nb;
    neighbors(i, nb);
    if(nb.size() < 6) return;
    const Pca_3 pca = compute_pca(pts, nb);
    if(!pca.valid || !(pca.lambda[2] < max_flatness * pca.lambda[1])) return;
    std::vector<double> angle;
    angle.reserve(nb.size());
    for(std::size_t j : nb)
    {
      if(j == i) continue;
      const Vec3 d = pts[j] - pts[i];
      const double u = d.dot(pca.axis[0]), v = d.dot(pca.axis[1]);
      if(u == 0. && v == 0.) continue;
      angle.push_back(std::atan2(v, u));
    }
    if(angle.size() < 5) return;
    std::sort(angle.begin(), angle.end());
    double widest = angle.front() + 2. * 3.14159265358979323846 - angle.back();
    for(std::size_t k = 1; k < angle.size(); ++k) widest = (std::max)(widest, angle[k] - angle[k - 1]);
    if(widest > gap) border[i] = 1;
  });
  return border;
}

} // namespace Feature_curves
} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_FEATURE_CURVES_DENOISE_H
