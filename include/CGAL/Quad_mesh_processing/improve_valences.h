// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_IMPROVE_VALENCES_H
#define CGAL_QUAD_MESH_PROCESSING_IMPROVE_VALENCES_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/rotate_quad_edge.h>
#include <CGAL/Quad_mesh_processing/internal/mesh_indices.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * improves the vertex valences of the quad mesh `pmesh` by edge rotations
 * (`rotate_quad_edge()`), without changing its numbers of vertices, edges and
 * faces, its topology or its feature graph. Each sweep visits every edge that
 * is neither a border nor a feature edge and applies the rotation (of the two
 * directions, the better one first) when it is a strict Pareto improvement on
 * the four vertices it changes: no more vertices off their ideal valence (4
 * inside, 3 on the boundary) and no larger sum of squared deviations from it,
 * one of them strictly smaller. The rotation itself is the transactional
 * operator: a refused rotation (inversion, degenerate result, existing
 * diagonal) leaves the mesh unchanged, and the next candidate is tried.
 *
 * The sweeps stop when one applies nothing or after `number_of_iterations`
 * sweeps. Every applied rotation decreases the sum, over the mesh, of the
 * number of irregular vertices and of the squared deviations (two non-negative
 * integers, neither grows and one shrinks), so the process terminates. It
 * typically cancels pairs of valence-3 and valence-5 vertices one edge apart.
 * The rotation moves the free ends of the rotated edge to the centroid of
 * their neighbours (see `rotate_quad_edge()`); no other vertex moves.
 * Deterministic: edges are visited in the order of `edges(pmesh)`.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph` (tested with `Surface_mesh` and `Polyhedron_3`)
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{number_of_iterations} \cgalParamDescription{the maximum number of sweeps} \cgalParamDefault{8} \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map} \cgalParamDescription{feature edges, never rotated} \cgalParamDefault{none} \cgalParamNEnd
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`} \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns the number of applied rotations.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
std::size_t improve_valences_by_edge_rotations(PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef CGAL::Static_boolean_property_map<typename GTr::edge_descriptor, false> No_ecm;
  typedef typename GetGeomTraits<PolygonMesh, CGAL_NP_CLASS>::type Traits;
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_property_map(CGAL::vertex_point, pmesh));
  auto ecm = choose_parameter<No_ecm>(get_parameter(np, internal_np::edge_is_constrained));
  const unsigned int sweeps = choose_parameter(get_parameter(np, internal_np::number_of_iterations), 8u);
  auto op_np = parameters::vertex_point_map(vpm).edge_is_constrained_map(ecm).geom_traits(
      choose_parameter<Traits>(get_parameter(np, internal_np::geom_traits)));

  auto valence = [&pmesh](typename GTr::vertex_descriptor v) { return internal::vertex_valence(v, pmesh); };
  auto on_border = [&pmesh](typename GTr::vertex_descriptor v) { return internal::is_boundary_vertex(v, pmesh); };

  // rotations keep the edge descriptors, so one list serves every sweep
  std::vector<typename GTr::edge_descriptor> es(edges(pmesh).begin(), edges(pmesh).end());
  std::size_t total = 0;
  for(unsigned int sweep = 0; sweep < sweeps; ++sweep)
  {
    std::size_t applied = 0;
    for(const auto e : es)
    {
      const auto h = halfedge(e, pmesh);
      if(is_border(h, pmesh) || is_border(opposite(h, pmesh), pmesh) || get(ecm, e)) continue;
      int f1, c1, f2, c2;
      internal::Operators::rotation_valence_change(h, Rotation_direction::counterclockwise, pmesh, valence, on_border, f1, c1);
      internal::Operators::rotation_valence_change(h, Rotation_direction::clockwise, pmesh, valence, on_border, f2, c2);
      const bool ok1 = internal::Operators::is_valence_improvement(f1, c1),
                 ok2 = internal::Operators::is_valence_improvement(f2, c2);
      if(!ok1 && !ok2) continue;
      const bool second_first = !ok1 || (ok2 && 4 * f2 + c2 > 4 * f1 + c1);
      const Rotation_direction order[2] = { second_first ? Rotation_direction::clockwise : Rotation_direction::counterclockwise,
                                            second_first ? Rotation_direction::counterclockwise : Rotation_direction::clockwise };
      for(int k = 0; k < 2; ++k)
      {
        const bool ok = order[k] == Rotation_direction::counterclockwise ? ok1 : ok2;
        if(!ok) continue;
        if(rotate_quad_edge(h, order[k], pmesh, op_np)) { ++applied; break; }
      }
    }
    total += applied;
    if(applied == 0) break;
  }
  return total;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_IMPROVE_VALENCES_H
