// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_MERGE_QUAD_EDGE_H
#define CGAL_QUAD_MESH_PROCESSING_MERGE_QUAD_EDGE_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/refinement_helpers.h>
#include <CGAL/Quad_mesh_processing/vertex_placement.h>

#include <array>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

namespace internal {
namespace Operators {

// One side of the merged edge: the vertex x = source(hs), merged with
// dd = source(prev(hs)) and ee = target(next(opposite(hs))).
template <typename PolygonMesh>
struct QE_side
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typename GTr::vertex_descriptor x, dd, ee;
  bool on_border = false;                              // x is a border vertex of valence 3 (no fan)
  std::vector<typename GTr::face_descriptor> fan;      // faces around x between the two merged quads
  std::vector<typename GTr::edge_descriptor> fan_edges; // edges x-q_j between consecutive fan faces
  std::vector<typename GTr::vertex_descriptor> seq;    // p, q1, s1, q2, ..., q_{k-1}, r
};

template <typename PolygonMesh>
Operation_result qe_side(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor hs, const PolygonMesh& pm,
                         QE_side<PolygonMesh>& s)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  s.x = source(hs, pm);
  s.dd = source(prev(hs, pm), pm);
  const halfedge_descriptor stop = next(opposite(hs, pm), pm); // x -> ee in the other merged quad
  s.ee = target(stop, pm);
  if(is_border_vertex(s.x, pm))
  {
    if(valence(s.x, pm) == 3 && is_border(opposite(prev(hs, pm), pm), pm) && is_border(opposite(stop, pm), pm))
    {
      s.on_border = true;
      return Operation_result();
    }
    return refuse(Operation_status::boundary,
                  "merge_quad_edge: an end of the edge is a border vertex that is not a valence-3 corner of the two quads");
  }
  if(is_border_vertex(s.dd, pm) || is_border_vertex(s.ee, pm))
    return refuse(Operation_status::boundary, "merge_quad_edge: a merged vertex is on the boundary but the edge end is not");
  halfedge_descriptor t = opposite(prev(hs, pm), pm); // x -> dd, in the first fan face
  for(std::size_t guard = 0;; ++guard)
  {
    if(is_border(t, pm) || guard > 100000)
      return refuse(Operation_status::boundary, "merge_quad_edge: the one-ring of an end of the edge reaches the boundary");
    if(!is_quad_face(face(t, pm), pm))
      return refuse(Operation_status::not_quad, "merge_quad_edge: a face of the one-ring is not a quad");
    s.fan.push_back(face(t, pm));
    const halfedge_descriptor t1 = next(t, pm), t2 = next(t1, pm), t3 = next(t2, pm);
    s.seq.push_back(target(t, pm));
    s.seq.push_back(target(t1, pm));
    const halfedge_descriptor tn = opposite(t3, pm); // x -> next neighbour
    if(tn == stop) break;
    s.fan_edges.push_back(edge(t3, pm));
    t = tn;
  }
  // seq holds, per fan face (x, n1, n2, n3): n1, n2. For the first face n1 == dd;
  // rebuild as p, q1, s1, q2, ..., q_{k-1}, r.
  // first face (x, dd, p, q1): dd, p; middle faces (x, q_j, s_j, q_{j+1}): q_j, s_j;
  // last face (x, q_{k-1}, r, ee): q_{k-1}, r.
  std::vector<typename GTr::vertex_descriptor> seq(s.seq.begin() + 1, s.seq.end());
  if(s.fan.size() < 2)
    return refuse(Operation_status::degenerate, "merge_quad_edge: an end of the edge has valence 3 (the merge would fold a quad)");
  if(s.seq[0] != s.dd)
    return refuse(Operation_status::degenerate, "merge_quad_edge: unexpected one-ring structure");
  s.seq.swap(seq); // p, q1, s1, q2, ..., q_{k-1}, r  (size 2k - 1)
  return Operation_result();
}

// merge_quad_edge() with a caller's acceptance test: `accept(plan)` is called on the
// Local_rebuild plan that passed validation, before it is committed; if it returns false,
// the call ends with a `degenerate` refusal (the other remeshings of the one-rings are
// tried after inversions only: tried after a refusal of qcoarsen()'s quality test too,
// they twisted the 48 x 24 torus of the remeshing test, Hausdorff 0.096 instead of
// 0.019 d_B).
template <typename PolygonMesh, typename NamedParameters, typename Accept>
Operation_result merge_quad_edge_if(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                    PolygonMesh& pmesh, const NamedParameters& np, const Accept& accept)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef Operator_parameters<PolygonMesh, NamedParameters> P;
  typedef typename boost::property_traits<typename P::VPM>::value_type Point;
  P prm(pmesh, np);
  const PolygonMesh& pm = pmesh;
  typedef typename P::Placement Group_placement;
  const Group_placement& group_placement = prm.placement;

  if(h == GTr::null_halfedge() || is_border(h, pm) || is_border(opposite(h, pm), pm))
    return refuse(Operation_status::invalid_input, "merge_quad_edge: the halfedge is null or on the border");
  const halfedge_descriptor h2 = opposite(h, pm);
  const face_descriptor f1 = face(h, pm), f2 = face(h2, pm);
  if(f1 == f2) return refuse(Operation_status::invalid_input, "merge_quad_edge: both sides of the edge are the same face");
  if(!is_quad_face(f1, pm) || !is_quad_face(f2, pm))
    return refuse(Operation_status::not_quad, "merge_quad_edge: a face of the edge is not a quad");

  const vertex_descriptor a = source(h, pm), b = target(h, pm), c = target(next(h, pm), pm),
                          d = target(next(next(h, pm), pm), pm), e = target(next(h2, pm), pm),
                          g = target(next(next(h2, pm), pm), pm);
  const std::array<vertex_descriptor, 6> six = { a, b, c, d, e, g };
  for(int i = 0; i < 6; ++i)
    for(int j = i + 1; j < 6; ++j)
      if(six[i] == six[j]) return refuse(Operation_status::degenerate, "merge_quad_edge: the two quads do not have six distinct corners");
  if(is_border(opposite(next(next(h, pm), pm), pm), pm) || is_border(opposite(next(next(h2, pm), pm), pm), pm))
    return refuse(Operation_status::boundary, "merge_quad_edge: an edge parallel to the merged edge is on the border");

  QE_side<PolygonMesh> sa, sb;
  Operation_result r = qe_side(h, pm, sa);
  if(!r) return r;
  r = qe_side(h2, pm, sb);
  if(!r) return r;

  // Region: all faces around the six corners.
  Flat_hash_map<face_descriptor, char> fan_set, region_set;
  for(face_descriptor f : sa.fan) fan_set.emplace(f, 1);
  for(face_descriptor f : sb.fan) fan_set.emplace(f, 1);
  if(fan_set.size() != sa.fan.size() + sb.fan.size() || fan_set.contains(f1) || fan_set.contains(f2))
    return refuse(Operation_status::degenerate, "merge_quad_edge: the one-rings of the two ends overlap");
  std::vector<face_descriptor> region;
  for(vertex_descriptor v : six)
    for(halfedge_descriptor k : CGAL::halfedges_around_target(v, pm))
    {
      if(is_border(k, pm)) continue;
      const face_descriptor f = face(k, pm);
      if(!is_quad_face(f, pm)) return refuse(Operation_status::not_quad, "merge_quad_edge: a face of the region is not a quad");
      if(region_set.emplace(f, 1).second) region.push_back(f);
    }

  // Features (seed 4.2.4.6). A collapsed feature edge ((a, d), (a, e), (b, c) or
  // (b, g)) is contracted: its curve loses it. The feature vertices of a group
  // must then be one path of regular feature vertices (feature valence 2)
  // joined by collapsed feature edges; a corner is never merged with another
  // feature vertex; the feature edges leaving a group stay distinct.
  const auto& ecm = prm.ecm;
  struct Group_features
  {
    std::array<vertex_descriptor, 3> g;   // {dd, x, ee}
    std::array<bool, 3> feature{ { false, false, false } };
    bool corner = false, border = false;
    int n_features = 0, n_collapsed = 0;  // feature vertices, collapsed feature edges
  };
  auto group_features = [&](const QE_side<PolygonMesh>& s, halfedge_descriptor e_dx, halfedge_descriptor e_xe,
                            Group_features& gf) -> Operation_result {
    gf.g = { s.dd, s.x, s.ee };
    for(int i = 0; i < 3; ++i)
    {
      std::size_t fval = 0;
      for(halfedge_descriptor k : CGAL::halfedges_around_target(gf.g[i], pm))
        if(get(ecm, edge(k, pm))) ++fval;
      gf.feature[i] = fval > 0;
      if(fval > 0) ++gf.n_features;
      if(fval > 0 && fval != 2) gf.corner = true;
      if(is_border_vertex(gf.g[i], pm)) gf.border = true;
    }
    const bool c_dx = get(ecm, edge(e_dx, pm)), c_xe = get(ecm, edge(e_xe, pm));
    gf.n_collapsed = int(c_dx) + int(c_xe);
    if(gf.n_features > 1)
    {
      if(gf.corner)
        return refuse(Operation_status::feature_violation, "merge_quad_edge: a feature corner would be merged with another feature vertex");
      if(gf.n_collapsed + 1 != gf.n_features)
        return refuse(Operation_status::feature_violation,
                      "merge_quad_edge: two feature vertices not joined by a collapsed feature edge would be merged");
      if(gf.border)
        return refuse(Operation_status::feature_violation, "merge_quad_edge: a contracted feature path would reach the boundary");
    }
    // feature edges leaving the group: distinct images, none inside the group
    std::unordered_set<vertex_descriptor> images;
    for(int i = 0; i < 3; ++i)
      for(halfedge_descriptor k : CGAL::halfedges_around_target(gf.g[i], pm))
      {
        if(!get(ecm, edge(k, pm))) continue;
        const vertex_descriptor w = source(k, pm);
        if(w == gf.g[0] || w == gf.g[1] || w == gf.g[2])
        {
          if(edge(k, pm) == edge(e_dx, pm) || edge(k, pm) == edge(e_xe, pm)) continue;
          return refuse(Operation_status::feature_violation, "merge_quad_edge: a feature edge inside a merged group would vanish");
        }
        vertex_descriptor img = w;
        if(w == a || w == d || w == e) img = a;
        else if(w == b || w == c || w == g) img = b;
        if(!images.insert(img).second)
          return refuse(Operation_status::feature_violation, "merge_quad_edge: two feature edges would become one");
      }
    return Operation_result();
  };
  Group_features gfa, gfb;
  r = group_features(sa, prev(h, pm), next(h2, pm), gfa);
  if(!r) return r;
  r = group_features(sb, prev(h2, pm), next(h, pm), gfb);
  if(!r) return r;
  {
    int n = 0;
    for(halfedge_descriptor k : { h, next(next(h, pm), pm), next(next(h2, pm), pm) })
      if(get(ecm, edge(k, pm))) ++n;
    if(n > 1) return refuse(Operation_status::feature_violation, "merge_quad_edge: two of the merged parallel edges are constrained");
  }
  for(const QE_side<PolygonMesh>* s : { &sa, &sb })
    for(auto ed : s->fan_edges)
      if(get(ecm, ed)) return refuse(Operation_status::feature_violation, "merge_quad_edge: a removed one-ring edge is constrained");

  // Groups and placement: a group with one feature vertex stays at it; a
  // contracted feature path of three vertices goes to its middle vertex `x`,
  // one of two vertices to the midpoint of its collapsed feature edge; the
  // other groups ask the placement policy.
  auto place = [&](const Group_features& gf, Point& p) {
    if(gf.n_features == 3) p = get(prm.vpm, gf.g[1]);
    else if(gf.n_features == 2)
    {
      const int i = gf.feature[0] ? 0 : 2; // the path is {g[i], x}
      const Point p0 = get(prm.vpm, gf.g[std::size_t(i)]), p1 = get(prm.vpm, gf.g[1]);
      p = CGAL::midpoint(p0, p1);
    }
    else if(gf.n_features == 1)
    {
      for(int i = 0; i < 3; ++i)
        if(gf.feature[std::size_t(i)]) p = get(prm.vpm, gf.g[std::size_t(i)]);
    }
    else
      p = triple_placement(group_placement, std::vector<vertex_descriptor>(gf.g.begin(), gf.g.end()), pm, prm.vpm);
  };
  Point pa, pb;
  place(gfa, pa);
  place(gfb, pb);

  // The remeshing of each one-ring: for an end of valence 4 there is one way;
  // for higher valences the triangle can wander in three ways (see below).
  // The first one is tried first; the others only when it inverts a quad.
  const int na = (sa.on_border || sa.fan.size() < 3) ? 1 : 3, nb = (sb.on_border || sb.fan.size() < 3) ? 1 : 3;
  Operation_result first_refusal;
  for(int variant_pair = 0; variant_pair < na * nb; ++variant_pair)
  {
    const int va = variant_pair % na, vb = variant_pair / na;
    Local_rebuild<PolygonMesh, Point> plan;
    plan.region = region;
    const int A = plan.id(a, prm.vpm), B = plan.id(b, prm.vpm);
    for(vertex_descriptor v : { d, e }) plan.removed[std::size_t(plan.id(v, prm.vpm))] = true;
    for(vertex_descriptor v : { c, g }) plan.removed[std::size_t(plan.id(v, prm.vpm))] = true;
    plan.move(A, pa);
    plan.move(B, pb);
    auto rl = [&](vertex_descriptor v) -> int {
      if(v == a || v == d || v == e) return A;
      if(v == b || v == c || v == g) return B;
      return plan.id(v, prm.vpm);
    };
    auto in_six = [&](vertex_descriptor v) { return v == a || v == b || v == c || v == d || v == e || v == g; };

    // Relabeled faces.
    for(face_descriptor f : plan.region)
    {
      for(halfedge_descriptor k : CGAL::halfedges_around_face(halfedge(f, pm), pm))
      {
        const int u = rl(source(k, pm)), v = rl(target(k, pm));
        if(u != v) plan.set_flag(u, v, get(ecm, edge(k, pm)));
      }
      if(f == f1 || f == f2 || fan_set.contains(f)) continue;
      // the region faces are quads (checked above)
      std::array<int, 4> cyc, comp;
      std::size_t m = 0, nc = 0;
      for(halfedge_descriptor k : CGAL::halfedges_around_face(halfedge(f, pm), pm)) cyc[m++] = rl(source(k, pm));
      for(std::size_t i = 0; i < 4; ++i)
        if(cyc[i] != cyc[(i + 3) % 4]) comp[nc++] = cyc[i];
      if(nc != 4)
        return refuse(Operation_status::degenerate, "merge_quad_edge: a quad of the region would lose a corner");
      plan.add_quad(comp[0], comp[1], comp[2], comp[3], { f });
    }
    // Re-quadrangulated one-rings.
    for(const QE_side<PolygonMesh>* s : { &sa, &sb })
    {
      if(s->on_border) continue;
      for(vertex_descriptor v : s->seq)
        if(in_six(v)) return refuse(Operation_status::degenerate, "merge_quad_edge: the one-ring of an end touches the merged quads twice");
      const int X = (s == &sa) ? A : B;
      const std::vector<vertex_descriptor>& q = s->seq; // p, q1, s1, ..., q_{k-1}, r
      const std::size_t kk = s->fan.size(), last = q.size() - 1;
      const int variant = (s == &sa) ? va : vb;
      if(variant == 0) // the edges (x, q_j) rotate to (x, s_j): a fan around x
        for(std::size_t j = 0; j + 1 < kk; ++j)
          plan.add_quad(X, rl(q[2 * j]), rl(q[2 * j + 1]), rl(q[2 * j + 2]), { s->fan[j], s->fan[j + 1] });
      else if(variant == 1) // the triangle wanders from (x, d) to (x, e) pivoting at p
      {
        for(std::size_t j = 1; j + 1 < kk; ++j)
          plan.add_quad(rl(q[0]), rl(q[2 * j - 1]), rl(q[2 * j]), rl(q[2 * j + 1]), { s->fan[j] });
        plan.add_quad(X, rl(q[0]), rl(q[last - 1]), rl(q[last]), { s->fan[0], s->fan[kk - 1] });
      }
      else // the triangle wanders from (x, e) to (x, d) pivoting at r
      {
        for(std::size_t j = 1; j + 1 < kk; ++j)
          plan.add_quad(rl(q[2 * j - 1]), rl(q[2 * j]), rl(q[2 * j + 1]), rl(q[last]), { s->fan[j] });
        plan.add_quad(X, rl(q[0]), rl(q[1]), rl(q[last]), { s->fan[0], s->fan[kk - 1] });
      }
    }

    // Relaxation of the one-ring vertices q_j that lose their edge to the merged
    // end: each goes to the centroid of its remaining neighbours (positions after
    // the merge), unless it is a border or feature vertex.
    for(const QE_side<PolygonMesh>* s : { &sa, &sb })
    {
      if(s->on_border) continue;
      for(std::size_t j = 1; j < s->seq.size(); j += 2)
      {
        const vertex_descriptor q = s->seq[j];
        if(is_border_vertex(q, pm) || is_feature_vertex(q, pm, ecm)) continue;
        double sum[3] = { 0., 0., 0. };
        std::size_t n = 0;
        for(halfedge_descriptor k : CGAL::halfedges_around_target(q, pm))
        {
          const vertex_descriptor w = source(k, pm);
          if(w == s->x) continue;
          const Point pw = plan.pos[std::size_t(rl(w))];
          for(int i = 0; i < 3; ++i) sum[i] += CGAL::to_double(pw[i]);
          ++n;
        }
        if(n == 0) continue;
        plan.move(rl(q), Point(sum[0] / double(n), sum[1] / double(n), sum[2] / double(n)));
      }
    }

    r = plan.validate(pm, prm.vpm, prm.gt, "merge_quad_edge");
    if(r && !accept(static_cast<const Local_rebuild<PolygonMesh, Point>&>(plan)))
      return refuse(Operation_status::degenerate, "merge_quad_edge: the caller's acceptance test refused the result");
    if(r)
    {
      Merge_hooks<typename P::Placement, PolygonMesh> hooks(prm.placement, pm);
      hooks.before(0, std::vector<vertex_descriptor>(gfa.g.begin(), gfa.g.end()));
      hooks.before(1, std::vector<vertex_descriptor>(gfb.g.begin(), gfb.g.end()));
      plan.commit(pmesh, prm.vpm, prm.ecm);
      hooks.after(0, a);
      hooks.after(1, b);
      return r;
    }
    if(variant_pair == 0) first_refusal = r;
    if(r.status() != Operation_status::inversion) break;
  }
  return first_refusal;
}

} // namespace Operators
} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * quadrilateral edge merge ("qeMerge", seed section 4.3.1.1): the two quads
 * `face(h) = (a, b, c, d)` and `face(opposite(h)) = (b, a, e, g)` of the edge
 * `(a, b) = (source(h), target(h))` are merged onto that edge: the vertex
 * groups `{d, a, e}` and `{c, b, g}` become one vertex each (`a` and `b` are
 * kept, the others are removed), and the three parallel edges `(d, c)`,
 * `(a, b)`, `(e, g)` become one edge. This turns the quads across the four
 * collapsed edges `(a, d)`, `(a, e)`, `(b, c)`, `(b, g)` into triangles (4, or
 * fewer when an end of the edge is on the boundary). The triangles are then
 * resolved inside the one-ring of each end, as in the seed, by rotating the
 * edge shared by a triangle and the next quad of the one-ring until the two
 * triangles are adjacent and form one quad. For an interior end `x` of
 * valence `k + 2` whose one-ring, from `d` to `e`, is the fan of quads
 * `(x, d, p, q1), (x, q1, s1, q2), ..., (x, q_{k-1}, r, e)`, the result is the
 * fan `(x, p, q1, s1), (x, s1, q2, s2), ..., (x, s_{k-2}, q_{k-1}, r)`: the
 * edges `(x, q_j)` are replaced by `(x, s_j)`, `k` faces become `k - 1`.
 * When this remeshing fails the inversion test and `k >= 3`, the two other
 * ways the triangle can wander are tried, in this order: pivoting at `p`
 * (`(p, q_j, s_j, q_{j+1})` for `j = 1..k-2` and `(x, p, q_{k-1}, r)`) and
 * pivoting at `r` (`(q_j, s_j, q_{j+1}, r)` and `(x, p, q1, r)`); the first
 * combination (over both ends) that passes every test is committed.
 *
 * Face count: `-4` when both ends are interior (the two quads and one quad per
 * resolved pair of triangles), `-3` when one end is a border vertex of valence
 * 3 whose two border edges are `(a, d)` and `(a, e)` (no triangle on that
 * side), `-2` when both ends are such border vertices. Vertex count: `-4`.
 *
 * Feature edges (seed 4.2.4.6): a collapsed edge `(a, d)`, `(a, e)`, `(b, c)`
 * or `(b, g)` may be a feature edge; it is contracted and its curve loses it.
 * This is allowed when the feature graph stays homeomorphic, decided on the two
 * groups only: the feature vertices of a group are at most one vertex, or a
 * path of regular feature vertices (feature valence 2) joined by collapsed
 * feature edges (e.g. a feature line `d, a, e` crossing the merged quads); a
 * corner (feature valence 1 or at least 3) never merges with another feature
 * vertex; a contracted path does not reach the boundary; no feature edge
 * joins two vertices of a group other than a collapsed one; and the feature
 * edges leaving a group have distinct images (no two curves join, no two
 * feature edges become one). The removed one-ring edges `(x, q_j)` must not be
 * feature edges.
 *
 * Placement of each merged group `{d, a, e}` (resp. `{g, b, c}`): a contracted
 * feature path of three vertices goes to its middle vertex `a`, one of two
 * vertices to the midpoint of its collapsed feature edge (the vertex stays on
 * its curve); a group with one feature vertex stays at that vertex (a corner
 * never moves); the other groups go to the position returned by the
 * placement policy (`get_placement`, by default `Centroid_placement`: the
 * centroid of the group, in the order `{d, a, e}`). The one-ring vertices `q_j`
 * that lose their edge to the merged end (on a regular grid, the new quad
 * `(x, p, q1, r)` has a flat angle at `q1`) are relaxed to the centroid of
 * their remaining neighbours, as the seed smooths the one-ring after each
 * deletion (section 4.3.3.1); border and feature vertices do not move.
 *
 * The operation is transactional (validated completely before the mesh is
 * modified, a refusal leaves the mesh unchanged). It is refused with
 * - `invalid_input`: `h` is null, or one side of `edge(h)` is the border or both sides are the same face;
 * - `not_quad`: a face of the affected region is not a quad;
 * - `degenerate`: the six corners are not distinct, an end is an interior vertex of
 *   valence 3, a face of the region would lose a corner or visit a vertex twice, or a
 *   quad would share two edges with another one (doublet);
 * - `boundary`: a merged vertex is on the boundary and the corresponding end is not
 *   a border vertex of valence 3 with border edges `(a, d)` and `(a, e)` (resp. for `b`),
 *   or `(d, c)` or `(e, g)` is a border edge;
 * - `feature_violation`: a removed one-ring edge `(x, q_j)` is constrained, two of the
 *   three merged parallel edges are constrained, or the feature rules above fail;
 * - `topology_change`: the result would be non-manifold, contain a multiple edge or
 *   change the Euler characteristic (Link condition of the merge);
 * - `inversion`: a new or modified quad would fail the exact corner test of
 *   `collapse_diagonal()` against its own reference normal or against the reference
 *   normals of the quads it replaces.
 *
 * The merged parallel edge is constrained if one of `(d, c)`, `(a, b)`, `(e, g)` was.
 * The cost is proportional to the size of the one-rings of the six corners.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param h a halfedge of the edge onto which its two quads are merged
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
 *     \cgalParamDescription{a read-write property map with `bool` values marking the feature edges; collapsed
 *                           feature edges are contracted under the feature rules above}
 *     \cgalParamDefault{no edge is constrained}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{get_placement}
 *     \cgalParamDescription{the placement of a merged vertex group without feature vertex: a model of the
 *                           `VertexPlacement` concept (see `Centroid_placement`) called with the group
 *                           `{d, a, e}` (resp. `{g, b, c}`), e.g. `QEM_placement` (which also sums the quadrics of
 *                           each group into `a`, resp. `b`) or a user functor; the legacy shape
 *                           `placement(std::array<vertex_descriptor, 3>, pmesh, vpm)` is accepted too}
 *     \cgalParamType{a model of `VertexPlacement`}
 *     \cgalParamDefault{`Centroid_placement()` (`Group_centroid_placement` is an alias)}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns an `Operation_result` that converts to `true` iff the merge was applied.
 */

template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Operation_result merge_quad_edge(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                 PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  return internal::Operators::merge_quad_edge_if(h, pmesh, np, [](const auto&) { return true; });
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_MERGE_QUAD_EDGE_H
