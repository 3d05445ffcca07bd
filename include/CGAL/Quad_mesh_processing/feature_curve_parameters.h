// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_FEATURE_CURVE_PARAMETERS_H
#define CGAL_QUAD_MESH_PROCESSING_FEATURE_CURVE_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Quad_mesh_processing {

// CGAL's list of named parameters is closed, so the options of the feature
// curve extraction that have no CGAL name get their own tag here and a free
// function in `Quad_mesh_processing::parameters` that wraps an existing
// parameter pack:
//
//   namespace QMP = CGAL::Quad_mesh_processing;
//   auto np = QMP::parameters::max_segment_length(0.02,
//             QMP::parameters::rmls_radius(0.04)).random_seed(7);
//
// The result is an ordinary CGAL parameter pack: CGAL's own options
// (`point_map`, `geom_traits`, `random_seed`, `callback`) chain on it with
// the usual member functions.
namespace internal_np {
using namespace CGAL::internal_np;
#define CGAL_QMP_FC_TAG(NAME) enum NAME##_t { NAME };
CGAL_QMP_FC_TAG(rmls_radius)
CGAL_QMP_FC_TAG(rmls_gaussian_scale)
CGAL_QMP_FC_TAG(residual_threshold)
CGAL_QMP_FC_TAG(max_segment_length)
CGAL_QMP_FC_TAG(upsampling_step)
CGAL_QMP_FC_TAG(upsampling_correlation)
CGAL_QMP_FC_TAG(growth_angle)
CGAL_QMP_FC_TAG(completion_aperture)
CGAL_QMP_FC_TAG(completion_range)
CGAL_QMP_FC_TAG(spline_tolerance)
CGAL_QMP_FC_TAG(spline_falloff)
CGAL_QMP_FC_TAG(segmentation_radius)
CGAL_QMP_FC_TAG(minimal_polyline_vertices)
CGAL_QMP_FC_TAG(feature_angle)
CGAL_QMP_FC_TAG(denoising_iterations)
CGAL_QMP_FC_TAG(denoising_radius)
CGAL_QMP_FC_TAG(candidate_stride)
CGAL_QMP_FC_TAG(fold_gain)
CGAL_QMP_FC_TAG(fold_bend)
CGAL_QMP_FC_TAG(max_rounding)
#undef CGAL_QMP_FC_TAG
} // namespace internal_np

namespace parameters {
using namespace CGAL::parameters;

#define CGAL_QMP_FC_PARAM(NAME, TYPE)                                                        \
  template <typename NP = CGAL::parameters::Default_named_parameters>                        \
  CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t, NP>                           \
  NAME(const TYPE& value, const NP& np = CGAL::parameters::default_values())                 \
  {                                                                                          \
    return CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t, NP>(value, np);      \
  }

/// \ingroup PkgQuadMeshProcessingRef
/// radius `R` of the robust MLS neighbourhoods (seed 3.1, 3.2.1, 3.2.2).
/// Default: `max(6 s, 8 sigma)`, `s` the average point spacing (mean distance to the 6 nearest
/// neighbours), `sigma` the noise estimated from the MLS residuals (`Feature_curves_3::noise_scale`).
CGAL_QMP_FC_PARAM(rmls_radius, double)
/// \ingroup PkgQuadMeshProcessingRef
/// spatial scale `h` of the Gaussian MLS weights `exp(-s^2/h^2)`. Default: `R / 2`.
CGAL_QMP_FC_PARAM(rmls_gaussian_scale, double)
/// \ingroup PkgQuadMeshProcessingRef
/// residual threshold `tau` of seed 3.2.1; a value `<= 0` (the default) selects
/// the automatic threshold, the mean residual over all points.
CGAL_QMP_FC_PARAM(residual_threshold, double)
/// \ingroup PkgQuadMeshProcessingRef
/// maximal polyline segment length `s_max` (seed 3.2.3). Default: `R`; on noisy input
/// (estimated noise above 0.1 spacings) `min(R, 3 s)`.
CGAL_QMP_FC_PARAM(max_segment_length, double)
/// \ingroup PkgQuadMeshProcessingRef
/// upsampling offset `alpha`, in units of `s_max` (seed 3.2.2). Default: 0.75.
CGAL_QMP_FC_PARAM(upsampling_step, double)
/// \ingroup PkgQuadMeshProcessingRef
/// upsampling correlation threshold `beta` (seed 3.2.2). Default: 0.7.
CGAL_QMP_FC_PARAM(upsampling_correlation, double)
/// \ingroup PkgQuadMeshProcessingRef
/// maximal angle in degrees between a growth step and the growth vector (seed 3.2.3). Default: 30.
CGAL_QMP_FC_PARAM(growth_angle, double)
/// \ingroup PkgQuadMeshProcessingRef
/// half aperture in degrees of the completion search cone (seed 3.2.4). Default: 60.
CGAL_QMP_FC_PARAM(completion_aperture, double)
/// \ingroup PkgQuadMeshProcessingRef
/// largest cone length of the completion search, in units of `s_max`; the
/// search widens over `(0, completion_range]` (seed 3.2.4). Default: 1.5, 3 on noisy input.
CGAL_QMP_FC_PARAM(completion_range, double)
/// \ingroup PkgQuadMeshProcessingRef
/// knot insertion tolerance of the B-spline fit (seed 3.2.5). Default: `s_max / 10` (the seed uses `s_max`, which leaves visible chord errors on curved features).
CGAL_QMP_FC_PARAM(spline_tolerance, double)
/// \ingroup PkgQuadMeshProcessingRef
/// fall-off `alpha` of the Gaussian data average of the B-spline fit, as an
/// arc length (converted to parameter units per curve). Default: `s_max / 2`.
CGAL_QMP_FC_PARAM(spline_falloff, double)
/// \ingroup PkgQuadMeshProcessingRef
/// radius `r` of the feature-aligned segmentation (seed 3.3.1). Default: the mean distance to the 20th nearest neighbour.
CGAL_QMP_FC_PARAM(segmentation_radius, double)
/// \ingroup PkgQuadMeshProcessingRef
/// grown polylines with fewer vertices are discarded as noise. Default: 3.
CGAL_QMP_FC_PARAM(minimal_polyline_vertices, std::size_t)
/// \ingroup PkgQuadMeshProcessingRef
/// smallest angle in degrees between the normals of two RMLS surfaces that
/// makes a sharp feature (the same threshold as the ground truth of
/// DESIGN.md section 4, `PMP::detect_sharp_edges`). Default: 30.
CGAL_QMP_FC_PARAM(feature_angle, double)
/// \ingroup PkgQuadMeshProcessingRef
/// passes of the feature-preserving bilateral denoising that runs before stage 1 on noisy input
/// (estimated noise above 0.1 spacings; see the manual, "Feature-Preserving Denoising"); 0 turns
/// it off. Default: automatic, one pass when the balls of the filter hold at least 100 input
/// points (median), none otherwise (on sparser clouds the denoised extraction was less accurate).
CGAL_QMP_FC_PARAM(denoising_iterations, unsigned int)
/// \ingroup PkgQuadMeshProcessingRef
/// neighbourhood radius of the denoising (distance weights `exp(-4 d^2 / r^2)`).
/// Default: `3 sigma`, `sigma` the estimated noise (`Feature_curves_3::noise_scale`).
CGAL_QMP_FC_PARAM(denoising_radius, double)
/// \ingroup PkgQuadMeshProcessingRef
/// on noisy input, stages 1 and 2 (residuals and projection) visit every `k`-th point only
/// (by index; 1: every point; 0: the automatic choice). Neighbouring points of a dense cloud share most of their RMLS
/// balls, so their projections are nearly the same points. Default: automatic, the stride of
/// the sparse search (see the manual, "The Stride of Stages 1 and 2"), and on clouds of at least
/// 250000 points the larger of it and `round(sqrt(p / 150))`, `p` the median number of points in
/// a ball of radius `R`; 1 on noise-free input.
CGAL_QMP_FC_PARAM(candidate_stride, unsigned int)
/// \ingroup PkgQuadMeshProcessingRef
/// on noisy input, the test for shallow edges in neighbourhoods where the robust search found a
/// single surface (see the manual, "Shallow Edges"): the planes on either side of the fold of a
/// quadric fitted there, refit by side, are an edge when they are at least `feature_angle` apart
/// and their capped residual sum of squares is at most `1 - g` times the quadric's. 0 turns the
/// test off; values in [0, 1). Default: 0.1. Unused on noise-free input.
CGAL_QMP_FC_PARAM(fold_gain, double)
/// \ingroup PkgQuadMeshProcessingRef
/// on noisy input, with the fold test on (`fold_gain` > 0), stage 1 also selects the points whose
/// residual is below `tau` but whose MLS quadric (the fit of the residual) bends strongly: the
/// larger of its principal curvatures times `R` is above this value. They go to the fold test
/// directly, with that quadric as their single surface (see the manual, "Bending Candidates").
/// A shallow edge bends the quadric of a ball without raising its largest residual above the
/// noise's. 0 turns this off; must be finite and non-negative. Default: 0.4. Unused on
/// noise-free input.
CGAL_QMP_FC_PARAM(fold_bend, double)
/// \ingroup PkgQuadMeshProcessingRef
/// on noisy input, a grown polyline is dropped when the mean rounding of the edge points near
/// it exceeds this value (see the manual, "Bending Candidates"): the mean offset, in units of
/// the estimated noise, of the points near each projection's line from the planes of their
/// sides, towards the inside of the wedge. Sharp edges give small negative values, edges rounded
/// with a radius close to `R` positive ones. Must not be NaN; `+infinity` turns the filter off.
/// Default: 0. Unused on noise-free input.
CGAL_QMP_FC_PARAM(max_rounding, double)

#undef CGAL_QMP_FC_PARAM
} // namespace parameters

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_FEATURE_CURVE_PARAMETERS_H
