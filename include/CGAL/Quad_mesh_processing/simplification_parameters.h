// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_SIMPLIFICATION_PARAMETERS_H
#define CGAL_QUAD_MESH_PROCESSING_SIMPLIFICATION_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

// Named parameters shared by the simplification algorithms (`simplify_quad_mesh()`,
// `qcoarsen()`) and the remeshing built on them. CGAL's list of names is closed, so
// each option gets a tag in `Quad_mesh_processing::internal_np` and a free function in
// `Quad_mesh_processing::parameters` that wraps an existing pack:
//
//   QMP::parameters::target_face_count(std::size_t(1000), CGAL::parameters::edge_is_constrained_map(ecm))
//
// The result is an ordinary CGAL pack: CGAL's options chain on it with member functions.

namespace CGAL {
namespace Quad_mesh_processing {

namespace internal_np {
using namespace CGAL::internal_np;
enum target_face_count_t { target_face_count };
enum max_relative_error_t { max_relative_error };
enum spatial_sorting_t { spatial_sorting };
enum edge_rotations_t { edge_rotations };
} // namespace internal_np

namespace parameters {
using namespace CGAL::parameters;

// CGAL_QMP_NAMED_PARAMETER(NAME): defines `parameters::NAME(value, np)` for the tag
// `internal_np::NAME_t`; used by every header of the package that adds an option.
#define CGAL_QMP_NAMED_PARAMETER(NAME)                                                      \
  template <typename T, typename NP = CGAL::parameters::Default_named_parameters>                \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t, NP>                                  \
  NAME(const T& value, const NP& np = CGAL::parameters::default_values())                        \
  {                                                                                              \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t, NP>(value, np);             \
  }

/// \ingroup PkgQuadMeshProcessingRef
/// stop condition of the simplification algorithms: the number of faces to reach
/// (`std::size_t`). Default: 0 (no face-count limit).
CGAL_QMP_NAMED_PARAMETER(target_face_count)
/// \ingroup PkgQuadMeshProcessingRef
/// error bound of the simplification algorithms (`double`), relative to the
/// bounding-box diagonal of the input. `simplify_quad_mesh()` and `qcoarsen()` bound the
/// distance both ways: they refuse every change that would leave a vertex of the input, or a
/// sample point of a new quad, farther than this from the other surface (see their "Stop" and
/// "Error bound" paragraphs), and their smoothing and shape passes keep the bound too
/// (`smooth_quad_mesh()`, `improve_quad_shapes()`). Default: infinite.
CGAL_QMP_NAMED_PARAMETER(max_relative_error)
/// \ingroup PkgQuadMeshProcessingRef
/// whether the simplification algorithms work on a copy of the mesh laid out in a spatially
/// coherent order, copied back at the end (`bool`); ignored with a user `vertex_point_map`.
/// Default: `true`. See `qcoarsen()`, "Spatial sorting": the descriptors of the mesh are all
/// new afterwards; `false` simplifies in place.
CGAL_QMP_NAMED_PARAMETER(spatial_sorting)
/// \ingroup PkgQuadMeshProcessingRef
/// whether the simplification algorithms apply valence-improving `rotate_quad_edge()` rotations
/// (`bool`). Default: `true`; `false` gives the deletion-only algorithms of the seed.
///
/// `qcoarsen()` rotates edges around each operation and over the whole mesh before the final
/// smoothing. The free ends of a rotated edge move to the centroid of their neighbours projected
/// to their tangent plane and corrected along the normal by their quadric, as in the local
/// smoothing (`rotate_quad_edge()` itself moves them to the centroid). After the sweeps over the
/// whole mesh, `improve_valences_by_edge_rotations()` runs too, with its chains of neutral
/// rotations, which cancel 3-5 pairs that no single rotation removes (pairs only: 0.6 points more
/// ideal vertices on organic meshes at 1/4, 6.7 on CAD meshes with their sharp edges). After the
/// final smoothing, up to four rounds of it, with its detours too, each followed by one more
/// smoothing pass and the shape passes (`improve_quad_shapes()`), whose better quads let more
/// chains through (issue 4's organic inputs at 1/4: 90.6 -> 93.0-93.3 % ideal).
///
/// `simplify_quad_mesh()` runs `improve_valences_by_edge_rotations()` after its collapses, before
/// its final smoothing, and once more after it, followed by one more smoothing pass.
///
/// In both, a rotation of `improve_valences_by_edge_rotations()` is refused when the centroid of
/// a new quad is farther from the input than a floor (0.008 d_B in `qcoarsen()`, 0.01 d_B in
/// `simplify_quad_mesh()`, or `max_relative_error` when it is lower) and than the replaced quads'
/// centroids.
CGAL_QMP_NAMED_PARAMETER(edge_rotations)

} // namespace parameters

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_SIMPLIFICATION_PARAMETERS_H
