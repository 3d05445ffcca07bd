// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_SPLIT_POLYCHORD_H
#define CGAL_QUAD_MESH_PROCESSING_SPLIT_POLYCHORD_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/polychords.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/refinement_helpers.h>

#include <array>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * polychord insertion (seed section 6.1.2): every quad of the polychord of
 * `edge(h)` is split into two quads by a new vertex on each edge the
 * polychord crosses, connected across the quad. This duplicates the
 * polychord: the new polychord runs next to the old one and no T-junction is
 * created. Open (boundary-to-boundary), closed and self-intersecting
 * polychords are supported; a quad crossed twice (a self-intersection) gets a
 * new vertex on each of its four edges and one at its centre, and is split
 * into four quads.
 *
 * Counts: let the polychord have `n` quad traversals, of which `2s` are in
 * its `s` self-intersection quads, and `m` crossed edges (`m = n` when it is
 * closed, `n + 1` when it is open). The operation adds `m + s` vertices and
 * `n + s` faces (a quad crossed once becomes two quads, a quad crossed twice
 * becomes four). The valences of the old vertices are unchanged, the new
 * vertices have valence 4 (3 on the boundary).
 *
 * Placement: the new vertex on a crossed edge is its midpoint; the centre of
 * a self-intersection quad is the centroid of its four corners.
 * Constrained edges: both halves of a split constrained edge are constrained;
 * the new edges inside the quads are not.
 *
 * The operation is transactional. It is refused with
 * - `invalid_input`: `h` is null or `edge(h)` has no incident face;
 * - `not_quad`: the polychord reaches a face that is not a quad;
 * - `inversion`: a new quad would fail the exact corner test (as in
 *   `collapse_diagonal()`) against its own reference normal or against the
 *   reference normal of the quad it splits (e.g. a strongly non-convex quad);
 * - `topology_change` or `degenerate`: the local validation of the result
 *   failed (not expected on a valid quad mesh).
 *
 * The cost is linear in the length of the polychord.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param h a halfedge of an edge crossed by the polychord to split
 * \param pmesh the quad mesh
 * \param np optional named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits}
 *     \cgalParamDescription{an instance of a geometric traits class providing `Orientation_3`,
 *                           `Construct_translated_point_3` and `Vector_3`}
 *     \cgalParamDefault{a \cgal Kernel deduced from the point type}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{a read-write property map with `bool` values marking the feature edges}
 *     \cgalParamDefault{no edge is constrained}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns an `Operation_result` that converts to `true` iff the split was applied.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Operation_result split_polychord(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                 PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  using namespace internal::Operators;
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::edge_descriptor edge_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef Operator_parameters<PolygonMesh, CGAL_NP_CLASS> P;
  typedef typename boost::property_traits<typename P::VPM>::value_type Point;
  P prm(pmesh, np);
  const PolygonMesh& pm = pmesh;

  if(h == GTr::null_halfedge() || (is_border(h, pm) && is_border(opposite(h, pm), pm)))
    return refuse(Operation_status::invalid_input, "split_polychord: the halfedge is null or its edge has no face");
  Polychord<PolygonMesh> pc;
  try { internal::trace_polychord(h, pm, pc); }
  catch(const Bad_input_error&)
  {
    return refuse(Operation_status::not_quad, "split_polychord: the polychord reaches a face that is not a quad");
  }

  Local_rebuild<PolygonMesh, Point> plan;
  // crossed edges -> new midpoint vertex
  std::unordered_map<edge_descriptor, int> mid;
  for(halfedge_descriptor k : pc.halfedges)
  {
    const Point p = get(prm.vpm, source(k, pm)), q = get(prm.vpm, target(k, pm));
    mid.emplace(edge(k, pm), plan.new_vertex(CGAL::midpoint(p, q)));
  }
  std::unordered_map<face_descriptor, int> seen;
  for(face_descriptor f : pc.faces)
    if(seen.emplace(f, 0).second) plan.region.push_back(f);

  for(face_descriptor f : plan.region)
  {
    std::array<halfedge_descriptor, 4> H;
    int i = 0;
    for(halfedge_descriptor k : CGAL::halfedges_around_face(halfedge(f, pm), pm)) H[i++ % 4] = k;
    std::array<int, 4> V, Mid;
    int crossed = 0, first = -1;
    for(int j = 0; j < 4; ++j)
    {
      V[j] = plan.id(source(H[j], pm), prm.vpm);
      auto it = mid.find(edge(H[j], pm));
      Mid[j] = (it != mid.end()) ? it->second : -1;
      if(Mid[j] >= 0) { ++crossed; if(first < 0) first = j; }
    }
    // flags of the (halves of the) sides
    for(int j = 0; j < 4; ++j)
    {
      const bool fl = get(prm.ecm, edge(H[j], pm));
      const int a = V[j], b = V[(j + 1) % 4];
      if(Mid[j] >= 0) { plan.set_flag(a, Mid[j], fl); plan.set_flag(Mid[j], b, fl); }
      else plan.set_flag(a, b, fl);
    }
    if(crossed == 2)
    {
      const int s = first; // crossed sides s and s + 2
      if(Mid[(s + 2) % 4] < 0)
        return refuse(Operation_status::degenerate, "split_polychord: a quad is crossed through two adjacent edges");
      const int v0 = V[s], v1 = V[(s + 1) % 4], v2 = V[(s + 2) % 4], v3 = V[(s + 3) % 4];
      const int m0 = Mid[s], m2 = Mid[(s + 2) % 4];
      plan.add_quad(v0, m0, m2, v3, { f });
      plan.add_quad(m0, v1, v2, m2, { f });
    }
    else if(crossed == 4)
    {
      double c[3] = { 0., 0., 0. };
      for(int j = 0; j < 4; ++j)
        for(int k = 0; k < 3; ++k) c[k] += 0.25 * CGAL::to_double(plan.pos[std::size_t(V[j])][k]);
      const int ctr = plan.new_vertex(Point(c[0], c[1], c[2]));
      for(int j = 0; j < 4; ++j)
        plan.add_quad(V[j], Mid[j], ctr, Mid[(j + 3) % 4], { f });
    }
    else
      return refuse(Operation_status::degenerate, "split_polychord: unexpected crossing pattern in a quad");
  }

  Operation_result r = plan.validate(pm, prm.vpm, prm.gt, "split_polychord");
  if(!r) return r;
  plan.commit(pmesh, prm.vpm, prm.ecm);
  return r;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_SPLIT_POLYCHORD_H
