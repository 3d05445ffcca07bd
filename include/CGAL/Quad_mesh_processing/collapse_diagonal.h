// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_COLLAPSE_DIAGONAL_H
#define CGAL_QUAD_MESH_PROCESSING_COLLAPSE_DIAGONAL_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/Flat_hash_map.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>
#include <CGAL/Quad_mesh_processing/vertex_placement.h>

#include <CGAL/boost/graph/Euler_operations.h>

#include <array>
#include <sstream>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

namespace internal {
namespace Operators {

// Everything collapse_diagonal needs to commit, computed by the check.
template <typename PolygonMesh, typename Point>
struct Diagonal_collapse_plan
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typename GTr::halfedge_descriptor h;
  typename GTr::vertex_descriptor a, b, c, d;
  Point position;
  bool feature_ab = false, feature_cb = false, feature_ad = false, feature_cd = false;
  bool doublet_b = false, doublet_d = false; // b (resp. d) is removed as a doublet after the merge
  // corners of the quad merged from the doublet at b (resp. d); the first one is the merged vertex
  std::array<typename GTr::vertex_descriptor, 4> merged_b, merged_d;
};

// Decides whether merging source(h) with target(next(h)) is valid; fills `plan`.
// Does not modify the mesh.
template <typename PolygonMesh, typename VPM, typename ECM, typename GT, typename Placement>
Operation_result check_collapse_diagonal(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                         const PolygonMesh& pm, const VPM& vpm, const ECM& ecm, const GT& gt,
                                         const Placement& placement,
                                         Diagonal_collapse_plan<PolygonMesh, typename boost::property_traits<VPM>::value_type>& plan)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef typename boost::property_traits<VPM>::value_type Point;

  if(h == GTr::null_halfedge() || is_border(h, pm))
    return refuse(Operation_status::invalid_input, "collapse_diagonal: the halfedge is null or a border halfedge");
  const face_descriptor f = face(h, pm);
  if(!is_quad_face(f, pm)) return refuse(Operation_status::not_quad, "collapse_diagonal: face(h) is not a quad");

  const vertex_descriptor a = source(h, pm), b = target(h, pm), c = target(next(h, pm), pm),
                          d = target(next(next(h, pm), pm), pm);
  if(a == b || a == c || a == d || b == c || b == d || c == d)
    return refuse(Operation_status::invalid_input, "collapse_diagonal: face(h) visits a vertex twice");

  // The faces around a and c; all must be quads.
  std::vector<face_descriptor> fa, fc;
  Flat_hash_map<vertex_descriptor, char> na; // virtual one-ring of a (all corners of its faces)
  for(halfedge_descriptor g : CGAL::halfedges_around_target(a, pm))
  {
    if(is_border(g, pm)) continue;
    if(!is_quad_face(face(g, pm), pm))
      return refuse(Operation_status::not_quad, "collapse_diagonal: a face around source(h) is not a quad");
    if(face(g, pm) != f) fa.push_back(face(g, pm));
    for(halfedge_descriptor k : CGAL::halfedges_around_face(g, pm))
      if(target(k, pm) != a) na.emplace(target(k, pm), 1);
  }
  for(halfedge_descriptor g : CGAL::halfedges_around_target(c, pm))
  {
    if(is_border(g, pm)) continue;
    if(!is_quad_face(face(g, pm), pm))
      return refuse(Operation_status::not_quad, "collapse_diagonal: a face around the opposite vertex is not a quad");
    if(face(g, pm) != f) fc.push_back(face(g, pm));
  }

  // Boundary and feature rules: a boundary or feature vertex is pinned.
  const bool ba = is_border_vertex(a, pm), bc = is_border_vertex(c, pm);
  if(ba && bc) return refuse(Operation_status::boundary, "collapse_diagonal: both merged vertices are on the boundary");
  const bool fta = is_feature_vertex(a, pm, ecm), ftc = is_feature_vertex(c, pm, ecm);
  if((fta || ba) && (ftc || bc))
    return refuse(Operation_status::feature_violation,
                  "collapse_diagonal: both merged vertices are constrained (feature or boundary vertices)");

  // Valences after the merge: b and d lose one edge, the merged vertex has
  // val(a) + val(c) - 2. An interior corner left with valence 2 is a doublet:
  // it is removed in the same transaction (its two quads become one, seed
  // 4.2.1.3), which costs its third neighbour y one more edge.
  struct Doublet
  {
    bool active = false;
    vertex_descriptor x, y;
    face_descriptor f1, f2;
    std::array<vertex_descriptor, 4> merged; // corners of the merged quad; merged[0] is the new vertex
  };
  Doublet dbl[2];
  Flat_hash_map<vertex_descriptor, std::size_t> lost; // extra edges lost by y vertices
  {
    // k enters the corner X = target(k) of face(h); u = source(k) is a merged vertex
    const halfedge_descriptor ks[2] = { h, next(next(h, pm), pm) };
    for(int i = 0; i < 2; ++i)
    {
      const halfedge_descriptor k = ks[i];
      const vertex_descriptor X = target(k, pm);
      const bool border_x = is_border_vertex(X, pm);
      const std::size_t val_x = valence(X, pm);
      if(val_x - 1 < (border_x ? 2u : 3u))
      {
        if(border_x || val_x != 3)
          return refuse(Operation_status::degenerate, "collapse_diagonal: the merge would leave a dangling vertex");
        const halfedge_descriptor o1 = opposite(k, pm), o2 = opposite(next(k, pm), pm); // X -> u, w -> X
        const vertex_descriptor t1 = target(next(o1, pm), pm), t2 = target(next(next(o1, pm), pm), pm);
        const vertex_descriptor s1 = target(next(o2, pm), pm), s2 = target(next(next(o2, pm), pm), pm);
        if(t2 != s1 || t1 == s2 || t1 == a || t1 == c || s2 == a || s2 == c)
          return refuse(Operation_status::degenerate, "collapse_diagonal: the doublet the merge would create cannot be removed");
        if(t2 == b || t2 == d)
          return refuse(Operation_status::degenerate, "collapse_diagonal: the doublet the merge would create cannot be removed");
        if(get(ecm, edge(k, pm)) || get(ecm, edge(next(k, pm), pm)) || get(ecm, edge(next(next(next(o1, pm), pm), pm), pm)))
          return refuse(Operation_status::feature_violation, "collapse_diagonal: the merge would create a doublet on a feature edge");
        dbl[i].active = true;
        dbl[i].x = X;
        dbl[i].y = t2;
        dbl[i].f1 = face(o1, pm);
        dbl[i].f2 = face(o2, pm);
        dbl[i].merged = { a, t1, t2, s2 };
        ++lost[t2];
      }
    }
  }
  if(!lost.all_of([&](vertex_descriptor y, std::size_t n) {
       return valence(y, pm) >= n + (is_border_vertex(y, pm) ? 2u : 3u);
     }))
    return refuse(Operation_status::degenerate, "collapse_diagonal: removing the created doublet would create another one");
  const std::size_t n_dbl = (dbl[0].active ? 1 : 0) + (dbl[1].active ? 1 : 0);
  if(valence(a, pm) + valence(c, pm) - 2 < n_dbl + ((ba || bc) ? 2u : 3u))
    return refuse(Operation_status::degenerate, "collapse_diagonal: the merged vertex would have too low a valence");

  // Link condition of the virtual diagonal edge (a, c): the virtual one-rings
  // (all corners of the incident quads, i.e. the quads triangulated from a and c)
  // share exactly b and d, and no face other than face(h) holds both a and c.
  // Exception: the third neighbour y of a corner that becomes a doublet is shared
  // through the two quads of that doublet only; these two quads are merged into
  // one, after which the virtual one-rings share b and d only.
  auto allowed_through_doublet = [&](vertex_descriptor w, face_descriptor g) {
    for(const Doublet& dd : dbl)
      if(dd.active && dd.y == w && (g == dd.f1 || g == dd.f2)) return true;
    return false;
  };
  for(face_descriptor g : fa)
    for(halfedge_descriptor k : CGAL::halfedges_around_face(halfedge(g, pm), pm))
    {
      const vertex_descriptor w = target(k, pm);
      if(w == c)
        return refuse(Operation_status::topology_change, "collapse_diagonal: another face holds both merged vertices");
      // a doublet's y must reach a only through the doublet's quads
      for(const Doublet& dd : dbl)
        if(dd.active && dd.y == w && g != dd.f1 && g != dd.f2)
          return refuse(Operation_status::topology_change,
                        "collapse_diagonal: the merged vertices have a common neighbour outside face(h) (Link condition)");
    }
  for(face_descriptor g : fc)
  {
    for(halfedge_descriptor k : CGAL::halfedges_around_face(halfedge(g, pm), pm))
    {
      const vertex_descriptor w = target(k, pm);
      if(w == a)
        return refuse(Operation_status::topology_change, "collapse_diagonal: another face holds both merged vertices");
      if(w != c && w != b && w != d && na.contains(w) && !allowed_through_doublet(w, g))
        return refuse(Operation_status::topology_change,
                      "collapse_diagonal: the merged vertices have a common neighbour outside face(h) (Link condition)");
    }
  }

  // Placement: a constrained vertex does not move.
  Point p;
  if(fta || ba) p = get(vpm, a);
  else if(ftc || bc) p = get(vpm, c);
  else p = diagonal_placement(placement, h, pm, vpm);
  if(!is_finite_point(p)) return refuse(Operation_status::invalid_input, "collapse_diagonal: the placement is not finite");

  // Geometry: every quad of the new one-ring keeps positive corner triangles
  // against the reference normal of the quad it replaces (exact predicates).
  auto check_faces = [&](const std::vector<face_descriptor>& fs) {
    for(face_descriptor g : fs)
    {
      bool away = false;
      for(const Doublet& dd : dbl)
        if(dd.active && (g == dd.f1 || g == dd.f2)) away = true;
      if(away) continue;
      std::array<Point, 4> old_q = quad_points<VPM>(g, pm, vpm), new_q;
      std::array<double, 3> n;
      if(!quad_reference_normal(old_q, n)) return false;
      int i = 0;
      for(halfedge_descriptor k : CGAL::halfedges_around_face(halfedge(g, pm), pm))
      {
        const vertex_descriptor w = source(k, pm);
        new_q[i] = (w == a || w == c) ? p : old_q[i];
        ++i;
      }
      if(!is_valid_new_quad(new_q, n, gt)) return false;
    }
    return true;
  };
  if(!check_faces(fa) || !check_faces(fc))
    return refuse(Operation_status::inversion,
                  "collapse_diagonal: a quad of the new one-ring would not be positively oriented against its reference normal");
  for(const Doublet& dd : dbl)
  {
    if(!dd.active) continue;
    std::array<Point, 4> q;
    for(int i = 0; i < 4; ++i) q[i] = (i == 0) ? p : Point(get(vpm, dd.merged[i]));
    for(face_descriptor g : { dd.f1, dd.f2 })
    {
      std::array<double, 3> n;
      if(!quad_reference_normal(quad_points<VPM>(g, pm, vpm), n) || !is_valid_new_quad(q, n, gt))
        return refuse(Operation_status::inversion,
                      "collapse_diagonal: the quad merged from a created doublet would not be positively oriented");
    }
  }
  plan.doublet_b = dbl[0].active;
  plan.doublet_d = dbl[1].active;
  plan.merged_b = dbl[0].merged;
  plan.merged_d = dbl[1].merged;

  plan.h = h;
  plan.a = a; plan.b = b; plan.c = c; plan.d = d;
  plan.position = p;
  plan.feature_ab = get(ecm, edge(h, pm));
  plan.feature_cb = get(ecm, edge(next(h, pm), pm));
  plan.feature_cd = get(ecm, edge(next(next(h, pm), pm), pm));
  plan.feature_ad = get(ecm, edge(prev(h, pm), pm));
  return Operation_result();
}

// Commits a plan accepted by check_collapse_diagonal; returns the merged vertex.
template <typename PolygonMesh, typename VPM, typename ECM, typename Point>
typename boost::graph_traits<PolygonMesh>::vertex_descriptor
apply_collapse_diagonal(const Diagonal_collapse_plan<PolygonMesh, Point>& plan, PolygonMesh& pm, VPM vpm, ECM ecm)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;

  const halfedge_descriptor h = plan.h;
  // Split the quad along the diagonal (a, c) into two triangles, then collapse
  // that triangle edge: the Link condition checked above implies CGAL's.
  const halfedge_descriptor hd = CGAL::Euler::split_face(prev(h, pm), next(h, pm), pm);
  CGAL_assertion(source(hd, pm) == plan.a || target(hd, pm) == plan.a);
  CGAL_assertion(CGAL::Euler::does_satisfy_link_condition(edge(hd, pm), pm));
  const vertex_descriptor v = CGAL::Euler::collapse_edge(edge(hd, pm), pm);
  put(vpm, v, plan.position);
  const std::pair<halfedge_descriptor, bool> vb = halfedge(v, plan.b, pm), vd = halfedge(v, plan.d, pm);
  CGAL_assertion(vb.second && vd.second);
  put(ecm, edge(vb.first, pm), plan.feature_ab || plan.feature_cb);
  put(ecm, edge(vd.first, pm), plan.feature_ad || plan.feature_cd);
  // the doublets created at b and d (validated by the check)
  for(int i = 0; i < 2; ++i)
  {
    if(!(i == 0 ? plan.doublet_b : plan.doublet_d)) continue;
    const vertex_descriptor x = (i == 0) ? plan.b : plan.d;
    CGAL_assertion(valence(x, pm) == 2);
    CGAL::Euler::remove_center_vertex(halfedge(x, pm), pm);
  }
  return v;
}

template <typename PolygonMesh, typename NP>
struct Operator_parameters
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GetVertexPointMap<PolygonMesh, NP>::type VPM;
  typedef typename GetGeomTraits<PolygonMesh, NP>::type GT;
  typedef Static_boolean_property_map<typename GTr::edge_descriptor, false> Default_ECM;
  typedef typename internal_np::Lookup_named_param_def<internal_np::edge_is_constrained_t, NP, Default_ECM>::type ECM;
  typedef typename internal_np::Lookup_named_param_def<internal_np::get_placement_policy_t, NP, Centroid_placement>::type Placement;
  typedef typename internal_np::Lookup_named_param_def<internal_np::visitor_t, NP, Default_operator_visitor>::type Visitor;

  VPM vpm;
  GT gt;
  ECM ecm;
  Placement placement;
  Visitor visitor;

  Operator_parameters(PolygonMesh& pm, const NP& np)
    : vpm(parameters::choose_parameter(parameters::get_parameter(np, internal_np::vertex_point),
                                       get_property_map(CGAL::vertex_point, pm))),
      gt(parameters::choose_parameter<GT>(parameters::get_parameter(np, internal_np::geom_traits))),
      ecm(parameters::choose_parameter<Default_ECM>(parameters::get_parameter(np, internal_np::edge_is_constrained))),
      placement(parameters::choose_parameter<Centroid_placement>(parameters::get_parameter(np, internal_np::get_placement_policy))),
      visitor(parameters::choose_parameter<Default_operator_visitor>(parameters::get_parameter(np, internal_np::visitor)))
  {}
};

// collapse_diagonal() with a caller's acceptance test: `accept(plan)` is called on the
// validated plan before the mesh changes; when it returns false, the merge is refused
// (status degenerate) and the mesh is untouched.
template <typename PolygonMesh, typename NamedParameters, typename Accept>
Operation_result collapse_diagonal_if(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                      PolygonMesh& pmesh, const NamedParameters& np, const Accept& accept)
{
  typedef Operator_parameters<PolygonMesh, NamedParameters> P;
  P prm(pmesh, np);
  Diagonal_collapse_plan<PolygonMesh, typename boost::property_traits<typename P::VPM>::value_type> plan;
  Operation_result r = check_collapse_diagonal(h, pmesh, prm.vpm, prm.ecm, prm.gt, prm.placement, plan);
  if(!r) return r;
  if(!accept(static_cast<const decltype(plan)&>(plan)))
    return refuse(Operation_status::degenerate, "collapse_diagonal: the caller's acceptance test refused the result");
  Merge_hooks<typename P::Placement, PolygonMesh> hooks(prm.placement, pmesh);
  hooks.before(0, { plan.a, plan.c });
  const auto v = apply_collapse_diagonal(plan, pmesh, prm.vpm, prm.ecm);
  hooks.after(0, v);
  notify_changed(std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>{ v }, pmesh, prm.visitor);
  return r;
}

} // namespace Operators
} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * quad vertex merge ("quMerge", seed section 4.2.1.2): merges `source(h)`
 * with the vertex opposite to it in `face(h)`, which removes `face(h)`.
 * Seen on the virtual triangulation that splits `face(h)` along that
 * diagonal, it is the collapse of the diagonal edge.
 *
 * The operation is transactional: it is validated completely before the mesh
 * is touched, and a refused call leaves the mesh, its points and the
 * constrained-edge map unchanged. It is refused when
 * - `h` is null or a border halfedge, or `face(h)` visits a vertex twice (`invalid_input`);
 * - `face(h)` or a face around one of the merged vertices is not a quad (`not_quad`);
 * - both merged vertices are on the boundary (`boundary`);
 * - both merged vertices are constrained, i.e. each is on the boundary or on a
 *   feature edge (`feature_violation`); a single constrained vertex stays where it is
 *   and the other one moves onto it, so the feature graph keeps its topology. Unlike
 *   `collapse_polychord()` and `merge_quad_edge()`, which may contract a crossed feature
 *   edge, this operator has no feature crossing to allow (seed 4.2.4.6): the merged
 *   vertices are opposite corners of a quad, never joined by an edge, so two feature
 *   vertices merged by it would join two curves or fold one (its two edges `(a, b)`,
 *   `(c, b)` would become one);
 * - the Link condition of the virtual diagonal fails: the merged vertices have a common
 *   neighbour (corner of an incident quad) other than the two remaining corners of
 *   `face(h)` (and than the third neighbour of a doublet corner, see below, reached
 *   through the doublet's two quads only), or another face holds both of them
 *   (`topology_change`);
 * - a remaining corner would become a border vertex of valence 1, or the doublet it
 *   would become cannot be removed (its removal would leave another vertex of valence
 *   2 or a degenerate quad), or the merged vertex would have valence below 3 (2 on the
 *   boundary) (`degenerate`);
 * - a created doublet would lie on a feature edge (`feature_violation`);
 * - a quad of the new one-ring of the merged vertex would have a corner triangle
 *   `(q[i], q[i+1], q[i-1])` that is not positively oriented against the reference
 *   normal of the quad before the merge, or against its own reference normal (`inversion`).
 *   The reference normal of a quad `p0..p3` is `n = cross(p2 - p0, p3 - p1)`, computed in
 *   double precision and scaled to the length of the longer diagonal; the test is
 *   `orientation(q[i], q[i+1], q[i-1], q[i] + n) == POSITIVE` for the four corners,
 *   evaluated with the exact (filtered) `Orientation_3` predicate of the traits on
 *   those points, without any tolerance. Passing it against its own normal means the
 *   quad has a positive scaled Jacobian; passing it against the old normal means it did
 *   not flip.
 *
 * Doublets (seed section 4.2.1.3): a remaining corner of valence 3 becomes a
 * doublet (an interior vertex of valence 2). It is removed in the same
 * transaction, its two quads being merged into one, exactly as
 * `remove_doublet()` does; the merged quad must pass the orientation test
 * against both quads it replaces. The whole result is validated before the
 * mesh is modified, so the mesh never holds a doublet after a successful call.
 *
 * Placement: a constrained (feature or boundary) vertex stays where it is;
 * otherwise the placement policy `get_placement` (by default the midpoint)
 * gives the position of the merged vertex.
 *
 * On success the merged vertex is one of the two old vertices, moved to the
 * placement; the two pairs of edges that become one edge each are merged and the
 * result is marked constrained if either was.
 * The cost is proportional to the size of the one-rings of the merged vertices.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param h a halfedge of the quad to remove; `source(h)` is merged with `target(next(h))`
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
 *   \cgalParamNBegin{get_placement}
 *     \cgalParamDescription{the placement of the merged vertex when neither vertex is constrained:
 *                           a model of the `VertexPlacement` concept (see `Centroid_placement`), called with the
 *                           group `{source(h), target(next(h))}`, e.g. `QEM_placement` (which also sums the
 *                           quadrics of the two vertices into the merged one) or a user functor; the legacy
 *                           shape `placement(h, pmesh, vpm)` is accepted too}
 *     \cgalParamType{a model of `VertexPlacement`}
 *     \cgalParamDefault{`Centroid_placement()` (the midpoint; `Midpoint_placement` is an alias)}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{visitor}
 *     \cgalParamDescription{a visitor with the interface of `Default_operator_visitor`, told the vertices of the changed region after a committed operation}
 *     \cgalParamDefault{`Default_operator_visitor()`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns an `Operation_result` that converts to `true` iff the merge was applied.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Operation_result collapse_diagonal(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                   PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  return internal::Operators::collapse_diagonal_if(h, pmesh, np, [](const auto&) { return true; });
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_COLLAPSE_DIAGONAL_H
