// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_HAUSDORFF_ERROR_H
#define CGAL_QUAD_MESH_PROCESSING_HAUSDORFF_ERROR_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/internal/Seeded_default_random.h>

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Quad_mesh_processing/internal/quad_triangulation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The result of `hausdorff_error()`. Distances are absolute except `relative`.
 */
struct Hausdorff_error
{
  double a_to_b = 0.;          ///< `max over samples p of A of d(p, B)`
  double b_to_a = 0.;          ///< `max over samples p of B of d(p, A)`
  double symmetric = 0.;       ///< `max(a_to_b, b_to_a)`
  double bbox_diagonal = 0.;   ///< the diagonal `d_B` of the bounding box of A (the input)
  double relative = 0.;        ///< `symmetric / bbox_diagonal` (the figure the package reports)
};

namespace internal {

template <typename PolygonMesh, typename VPM, typename TriangleMesh>
void triangulated_copy(const PolygonMesh& pm, VPM vpm, TriangleMesh& tm)
{
  CGAL::copy_face_graph(pm, tm, parameters::vertex_point_map(vpm));
  if(!CGAL::is_triangle_mesh(tm))
    internal::triangulate_quads_consistently(tm);
}

} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * computes the symmetric Hausdorff distance between the polygon meshes `a`
 * (the input, whose bounding-box diagonal normalizes the result) and `b`,
 * with `CGAL::Polygon_mesh_processing::approximate_Hausdorff_distance()`
 * applied in both directions to triangulated copies of the meshes. Each quad
 * is split along the diagonal that `CGAL::Polygon_mesh_processing::triangulate_faces()`
 * chooses (the one whose two triangles have the larger dot product of their
 * unnormalized normals); when both diagonals tie (a planar rectangle, a square
 * with one corner lifted), along the one through the lexicographically smallest
 * corner, so that the result does not depend on the halfedge a face starts at.
 * Other faces are triangulated by `triangulate_faces()`.
 *
 * Each mesh is sampled at its vertices, along its edges and with
 * `samples_per_mesh` random points on its faces (uniform by area, seed
 * `random_seed`), so the result is deterministic. The meshes need not be
 * quad meshes.
 *
 * \tparam PolygonMeshA, PolygonMeshB models of `FaceGraph`
 * \throws Bad_input_error if a mesh is empty or has a non-finite coordinate.
 */
template <typename PolygonMeshA, typename PolygonMeshB,
          typename NamedParametersA = parameters::Default_named_parameters,
          typename NamedParametersB = parameters::Default_named_parameters>
Hausdorff_error hausdorff_error(const PolygonMeshA& a, const PolygonMeshB& b,
                                std::size_t samples_per_mesh = 100000, unsigned int random_seed = 0,
                                const NamedParametersA& npa = parameters::default_values(),
                                const NamedParametersB& npb = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  namespace PMP = CGAL::Polygon_mesh_processing;
  typedef typename GetGeomTraits<PolygonMeshA, NamedParametersA>::type GT;
  typedef typename GT::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Triangle_mesh;

  auto vpma = choose_parameter(get_parameter(npa, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, a));
  auto vpmb = choose_parameter(get_parameter(npb, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, b));

  for(const Mesh_validity& r : { check_mesh_validity(a, npa), check_mesh_validity(b, npb) })
  {
    if(!r.combinatorially_valid || r.is_empty())
      throw Bad_input_error(Bad_input_error::EMPTY, "hausdorff_error: a mesh is empty or invalid");
    if(!r.is_finite())
      throw Bad_input_error(Bad_input_error::NON_FINITE, "hausdorff_error: a mesh has a non-finite coordinate");
  }

  Triangle_mesh ta, tb;
  internal::triangulated_copy(a, vpma, ta);
  internal::triangulated_copy(b, vpmb, tb);

  Hausdorff_error r;
  const CGAL::Bbox_3 box = PMP::bbox(ta);
  r.bbox_diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                              CGAL::square(box.zmax() - box.zmin()));
  const std::size_t n = (std::max)(samples_per_mesh, std::size_t(1));
  const internal::Seeded_default_random seeded(random_seed); // the points inside the faces too
  r.a_to_b = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
      ta, tb, parameters::number_of_points_on_faces(n).random_seed(random_seed));
  r.b_to_a = PMP::approximate_Hausdorff_distance<CGAL::Sequential_tag>(
      tb, ta, parameters::number_of_points_on_faces(n).random_seed(random_seed + 1));
  r.symmetric = (std::max)(r.a_to_b, r.b_to_a);
  r.relative = r.bbox_diagonal > 0. ? r.symmetric / r.bbox_diagonal : 0.;
  return r;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_HAUSDORFF_ERROR_H
