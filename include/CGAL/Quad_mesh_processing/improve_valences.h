// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_IMPROVE_VALENCES_H
#define CGAL_QUAD_MESH_PROCESSING_IMPROVE_VALENCES_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/rotate_quad_edge.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/quality_guard.h>
#include <CGAL/Quad_mesh_processing/internal/mesh_indices.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <utility>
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
 * When a sweep applies nothing, a sweep of rotation pairs follows: a rotation
 * that changes neither figure (it moves a valence-3 or valence-5 vertex by one
 * edge) is applied, and kept only if an edge at a corner of its two new quads
 * then has an improving rotation, which is applied too; otherwise it is
 * rotated back and the vertices of the two quads get their positions back. This
 * cancels pairs of irregular vertices two edges apart, which no single rotation
 * can (fandisk remeshed to 5,000 quads: 251 -> 209 irregular vertices).
 *
 * The sweeps stop when neither kind applies anything or after
 * `number_of_iterations` sweeps. Every applied rotation or pair decreases the
 * sum, over the mesh, of the number of irregular vertices and of the squared
 * deviations (two non-negative integers, neither grows and one shrinks), so
 * the process terminates. The one exception is a neutral rotation whose
 * reversal is refused by the operator: it stays (it changes no valence) and
 * counts as one rotation; the sweep limit bounds those. The process typically
 * cancels pairs of valence-3 and valence-5 vertices one or two edges apart.
 * The rotation moves the free ends of the rotated edge to the centroid of
 * their neighbours (see `rotate_quad_edge()`); no other vertex moves.
 *
 * <b>Quality guard</b> (not in the seed): a rotation that the operator accepts
 * is still refused when the worst scaled Jacobian of its two new quads and of
 * the quads around its moved ends would fall below `min(0.2, the worst of
 * them before)`: near a straight feature line, the valence rule alone rotates
 * edges into quads with a flat corner (fandisk remeshed to 5,000 quads: the
 * base mesh went from no quad below 0.1 to 7, each split into children with a
 * corner of almost 180 degrees). The corners between two feature or border
 * edges of the two quads are compared on their own in the same way (as in
 * `qcoarsen()`: a bad quad must not excuse a flat corner that no smoothing can
 * move). Rotating an edge back in the pair sweep is not guarded (it restores
 * the previous quads).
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
 * \returns the number of applied rotations (two for a pair; a neutral rotation
 *          that was rotated back is not counted).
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

  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
  const Rotation_direction directions[2] = { Rotation_direction::counterclockwise, Rotation_direction::clockwise };
  // the guarded rotation (the pair sweep rotates back with rotate_quad_edge() itself)
  auto rotate = [&](halfedge_descriptor h, Rotation_direction dir) {
    return internal::Operators::rotate_quad_edge_if(h, dir, pmesh, op_np, [&](const auto& plan) {
      return internal::Operators::edge_rotation_quality(plan, pmesh, vpm, ecm).acceptable(internal::Operators::default_rotation_quality_bound);
    });
  };
  auto rotatable = [&](typename GTr::edge_descriptor e) {
    const auto h = halfedge(e, pmesh);
    return !is_border(h, pmesh) && !is_border(opposite(h, pmesh), pmesh) && !get(ecm, e);
  };
  // an improving rotation of an edge, other than edge(h), at a corner of the two quads of h, applied
  std::vector<vertex_descriptor> corners;
  auto improve_near = [&](halfedge_descriptor h) {
    corners.clear();
    for(const halfedge_descriptor side : { h, opposite(h, pmesh) })
      for(const vertex_descriptor x : CGAL::vertices_around_face(side, pmesh)) corners.push_back(x);
    for(const vertex_descriptor x : corners)
      for(const halfedge_descriptor g : CGAL::halfedges_around_target(x, pmesh))
      {
        if(edge(g, pmesh) == edge(h, pmesh) || !rotatable(edge(g, pmesh))) continue;
        for(const Rotation_direction dir : directions)
        {
          int f, c;
          internal::Operators::rotation_valence_change(g, dir, pmesh, valence, on_border, f, c);
          if(internal::Operators::is_valence_improvement(f, c) && rotate(g, dir)) return true;
        }
      }
    return false;
  };
  // the sweep of rotation pairs (a neutral rotation, then an improving one next to it)
  auto pair_sweep = [&](const std::vector<typename GTr::edge_descriptor>& edges_to_visit) {
    std::size_t applied = 0;
    std::vector<std::pair<vertex_descriptor, Point>> saved;
    for(const auto e : edges_to_visit)
    {
      if(!rotatable(e)) continue;
      const halfedge_descriptor h = halfedge(e, pmesh);
      for(int k = 0; k < 2; ++k)
      {
        int f, c;
        internal::Operators::rotation_valence_change(h, directions[k], pmesh, valence, on_border, f, c);
        if(f != 0 || c != 0) continue;
        saved.clear();
        for(const halfedge_descriptor side : { h, opposite(h, pmesh) })
          for(const vertex_descriptor x : CGAL::vertices_around_face(side, pmesh)) saved.emplace_back(x, get(vpm, x));
        if(!rotate(h, directions[k])) continue;
        if(improve_near(h)) { applied += 2; break; }
        // rotating edge(h) back restores the connectivity, the saved points the geometry
        if(!rotate_quad_edge(h, directions[1 - k], pmesh, op_np)) { ++applied; break; }
        for(const auto& xp : saved) put(vpm, xp.first, xp.second);
      }
    }
    return applied;
  };

  // rotations keep the edge descriptors, so one list serves every sweep
  std::vector<typename GTr::edge_descriptor> es(edges(pmesh).begin(), edges(pmesh).end());
  std::size_t total = 0;
  for(unsigned int sweep = 0; sweep < sweeps; ++sweep)
  {
    std::size_t applied = 0;
    for(const auto e : es)
    {
      if(!rotatable(e)) continue;
      const auto h = halfedge(e, pmesh);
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
        if(rotate(h, order[k])) { ++applied; break; }
      }
    }
    if(applied == 0) applied = pair_sweep(es);
    total += applied;
    if(applied == 0) break;
  }
  return total;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_IMPROVE_VALENCES_H
