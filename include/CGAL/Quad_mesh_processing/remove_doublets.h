// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_REMOVE_DOUBLETS_H
#define CGAL_QUAD_MESH_PROCESSING_REMOVE_DOUBLETS_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <array>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {
namespace Operators {

// the placement of a diagonal collapse at a fixed point (the doublet vertex's)
template <typename VPM>
struct Doublet_vertex_placement
{
  typedef typename boost::property_traits<VPM>::value_type Point;
  explicit Doublet_vertex_placement(const Point& p) : point(p) {}
  template <typename PolygonMesh, typename VertexPointMap>
  Point operator()(const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>&, const PolygonMesh&,
                   const VertexPointMap&) const
  {
    return point;
  }
  Point point;
};

template <typename PolygonMesh>
bool is_doublet_vertex(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v, const PolygonMesh& pm)
{
  return halfedge(v, pm) != boost::graph_traits<PolygonMesh>::null_halfedge() && !is_border_vertex(v, pm) &&
         valence(v, pm) == 2;
}

template <typename PolygonMesh, typename VPM, typename ECM, typename GT>
Operation_result remove_doublet_impl(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v,
                                     PolygonMesh& pm, VPM vpm, ECM ecm, const GT& gt,
                                     typename boost::graph_traits<PolygonMesh>::vertex_descriptor* removed_vertex = nullptr,
                                     std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>* cores = nullptr)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef typename boost::property_traits<VPM>::value_type Point;

  if(v == GTr::null_vertex() || halfedge(v, pm) == GTr::null_halfedge())
    return refuse(Operation_status::invalid_input, "remove_doublet: the vertex is null or isolated");
  if(is_border_vertex(v, pm))
    return refuse(Operation_status::invalid_input, "remove_doublet: the vertex is on the boundary (not a doublet)");
  if(valence(v, pm) != 2)
    return refuse(Operation_status::invalid_input, "remove_doublet: the vertex does not have valence 2 (not a doublet)");

  // h: x1 -> v in f1 = (x1, v, y1, p); f2 = (y1, v, x1, q).
  const halfedge_descriptor h = halfedge(v, pm);
  const halfedge_descriptor h2 = opposite(next(h, pm), pm); // y1 -> v in f2
  const face_descriptor f1 = face(h, pm), f2 = face(h2, pm);
  if(f1 == f2) return refuse(Operation_status::degenerate, "remove_doublet: both sides of the doublet are the same face");
  if(!is_quad_face(f1, pm) || !is_quad_face(f2, pm))
    return refuse(Operation_status::not_quad, "remove_doublet: a face of the doublet is not a quad");

  const vertex_descriptor x1 = source(h, pm), y1 = source(h2, pm);
  const vertex_descriptor p = target(next(next(h, pm), pm), pm);
  const vertex_descriptor q = target(next(next(h2, pm), pm), pm);
  if(p == q || x1 == y1 || p == v || q == v)
    return refuse(Operation_status::degenerate, "remove_doublet: the merged quad would visit a vertex twice");

  // One of the two quads collapsed along its diagonal through v (v merged with the opposite
  // corner, placed by `placement`): the connectivity of the merge, with the opposite corner moved.
  const halfedge_descriptor in_f1 = next(h, pm), in_f2 = next(h2, pm); // v -> y1 in f1, v -> x1 in f2
  auto collapse_one = [&](const auto& placement, Operation_result& r1, Operation_result& r2) {
    Diagonal_collapse_plan<PolygonMesh, Point> plan;
    for(int k = 0; k < 2; ++k)
    {
      Operation_result& r = k == 0 ? r1 : r2;
      r = check_collapse_diagonal(k == 0 ? in_f1 : in_f2, pm, vpm, ecm, gt, placement, plan);
      if(!r) continue;
      const vertex_descriptor kept = apply_collapse_diagonal(plan, pm, vpm, ecm);
      if(removed_vertex) *removed_vertex = (kept == plan.a) ? plan.c : plan.a;
      if(cores) cores->push_back(kept);
      return true;
    }
    return false;
  };

  const bool feature = get(ecm, edge(h, pm)) || get(ecm, edge(h2, pm));
  if(feature)
  {
    // Feature doublet (seed 4.2.4.6): merging the two quads would delete the feature
    // edges (x1, v) and (v, y1). Collapse one of the two quads onto the feature
    // instead (merge v, which stays, with the opposite corner); this removes the
    // doublet and keeps the feature curve. Try both quads.
    Operation_result r1, r2;
    if(collapse_one(Midpoint_placement(), r1, r2)) return Operation_result();
    return Operation_result(r1.status(), "remove_doublet (feature doublet): neither quad can be collapsed onto the feature: " +
                                             r1.message() + "; " + r2.message());
  }

  // The merged quad (y1, p, x1, q) must have positive corners against the
  // reference normals of both replaced quads.
  const std::array<Point, 4> nq = { get(vpm, y1), get(vpm, p), get(vpm, x1), get(vpm, q) };
  bool merge_valid = true;
  for(face_descriptor g : { f1, f2 })
  {
    std::array<double, 3> n;
    if(!quad_reference_normal(quad_points<VPM>(g, pm, vpm), n) || !is_valid_new_quad(nq, n, gt)) merge_valid = false;
  }
  if(!merge_valid)
  {
    // The same connectivity with the opposite corner p (or q) moved: a diagonal collapse of
    // f1 (or f2) through v, the merged vertex at the midpoint of v and p, then at v (libhedra's
    // dragon: 3 of its 11 doublets, whose merged quad is concave or folded)
    Operation_result r1, r2;
    if(collapse_one(Midpoint_placement(), r1, r2) || collapse_one(Doublet_vertex_placement<VPM>(get(vpm, v)), r1, r2))
      return Operation_result();
    return refuse(Operation_status::inversion,
                  "remove_doublet: the merged quad would not be positively oriented against the replaced quads, "
                  "and neither quad can be collapsed through the doublet vertex instead");
  }

  CGAL::Euler::remove_center_vertex(h, pm);
  if(removed_vertex) *removed_vertex = v;
  if(cores) { cores->push_back(x1); cores->push_back(y1); }
  return Operation_result();
}

} // namespace Operators
} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * doublet removal (seed section 4.2.1.3): `v` is an interior vertex of
 * valence 2, whose two quads share its two edges. The two quads are merged
 * into one quad (the vertex and its two edges are removed).
 *
 * When the merged quad would not be valid where its corners are (it is concave or
 * folded against a replaced quad: a doublet vertex pulled across the diagonal, or a
 * crumpled region), one of the two quads is collapsed along its diagonal through `v`
 * instead, as `collapse_diagonal()` would do: the result has the connectivity of the
 * merge, with the corner opposite `v` in that quad moved to the midpoint of it and `v`,
 * or else to `v`. The first of these four candidates (first quad, then second, midpoint
 * before `v`) that passes the exact tests of `collapse_diagonal()` is applied. Not in the
 * seed; 3 of the 11 doublets of the libhedra dragon need it.
 *
 * Feature doublet (seed section 4.2.4.6): if one of the two edges of `v` is
 * constrained, merging the quads would delete feature edges. Then one of the
 * two quads is collapsed onto the feature instead, as `collapse_diagonal()`
 * from `v` would do (`v` stays where it is, the opposite corner is merged
 * into it), which also removes the doublet and keeps the feature curve; the
 * first quad for which this is valid is used. (The seed collapses both quads
 * at once; collapsing one is enough to remove the doublet and removes fewer
 * elements.)
 *
 * The operation is transactional: a refused call leaves the mesh unchanged. It
 * is refused when `v` is not an interior vertex of valence 2 (`invalid_input`),
 * a face of the doublet is not a quad (`not_quad`), the merged quad would visit
 * a vertex twice (`degenerate`), or the merged quad is not positively oriented
 * against the reference normals of both replaced quads and its own (same exact test
 * as `collapse_diagonal()`) and none of the four diagonal collapses is valid either
 * (`inversion`). In the feature case, the refusal of `collapse_diagonal()` on the first
 * quad is returned.
 *
 * The merged quad may itself form a new doublet with a neighbour (when a
 * corner drops to valence 2); `remove_doublets()` removes those as well.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param v the doublet vertex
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
 *   \cgalParamNBegin{visitor}
 *     \cgalParamDescription{a visitor with the interface of `Default_operator_visitor`, told the vertices of the changed region after a committed operation}
 *     \cgalParamDefault{`Default_operator_visitor()`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns an `Operation_result` that converts to `true` iff the doublet was removed.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Operation_result remove_doublet(typename boost::graph_traits<PolygonMesh>::vertex_descriptor v,
                                PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  internal::Operators::Operator_parameters<PolygonMesh, CGAL_NP_CLASS> prm(pmesh, np);
  std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor> cores;
  Operation_result r = internal::Operators::remove_doublet_impl(v, pmesh, prm.vpm, prm.ecm, prm.gt, nullptr, &cores);
  if(r) internal::Operators::notify_changed(cores, pmesh, prm.visitor);
  return r;
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * removes doublets with `remove_doublet()` until none is left that can be
 * removed: every interior vertex of valence 2 is tried, and the corners whose
 * valence drops to 2 are tried in turn. Doublets whose removal is refused stay.
 * The first pass visits every vertex (linear time); use `remove_doublet()` on
 * the vertices an operation touched to stay local.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param pmesh the quad mesh
 * \param np optional named parameters, as for `remove_doublet()` (the visitor is told
 *           the changed region of every removal)
 *
 * \returns the number of doublets removed.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
std::size_t remove_doublets(PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  internal::Operators::Operator_parameters<PolygonMesh, CGAL_NP_CLASS> prm(pmesh, np);

  std::vector<vertex_descriptor> work;
  for(vertex_descriptor v : vertices(pmesh))
    if(internal::Operators::is_doublet_vertex(v, pmesh)) work.push_back(v);
  std::size_t removed = 0;
  std::unordered_set<vertex_descriptor> dead; // removed vertices (their descriptors are no longer valid)
  // Each pass may turn a neighbour into a doublet; passes repeat over the
  // neighbours only. Every success removes a face, so this terminates.
  while(!work.empty())
  {
    std::vector<vertex_descriptor> next_work;
    for(vertex_descriptor v : work)
    {
      // a vertex of the list may have been removed by a previous removal
      if(dead.count(v)) continue;
      if(!internal::Operators::is_doublet_vertex(v, pmesh)) continue;
      std::vector<vertex_descriptor> ring;
      for(auto h : CGAL::halfedges_around_face(halfedge(v, pmesh), pmesh)) ring.push_back(target(h, pmesh));
      for(auto h : CGAL::halfedges_around_face(opposite(next(halfedge(v, pmesh), pmesh), pmesh), pmesh)) ring.push_back(target(h, pmesh));
      vertex_descriptor gone = GTr::null_vertex();
      std::vector<vertex_descriptor> cores;
      if(internal::Operators::remove_doublet_impl(v, pmesh, prm.vpm, prm.ecm, prm.gt, &gone, &cores))
      {
        internal::Operators::notify_changed(cores, pmesh, prm.visitor);
        ++removed;
        dead.insert(gone);
        for(vertex_descriptor w : ring)
          if(w != gone) next_work.push_back(w);
      }
    }
    work.swap(next_work);
  }
  return removed;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_REMOVE_DOUBLETS_H
