// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_ROTATE_QUAD_EDGE_H
#define CGAL_QUAD_MESH_PROCESSING_ROTATE_QUAD_EDGE_H

#include <CGAL/Quad_mesh_processing/Operation_result.h>
#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/operator_helpers.h>

#include <CGAL/boost/graph/helpers.h>

#include <array>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The direction of `rotate_quad_edge()`, seen with the normal of the faces
 * (their orientation) pointing at the viewer.
 */
enum class Rotation_direction
{
  /// each end of the edge moves one corner forward along the face it leaves
  /// the edge in: `target(h)` is replaced by `target(next(h))` and `source(h)`
  /// by `target(next(opposite(h)))`
  counterclockwise,
  /// each end moves one corner backward: `target(h)` is replaced by
  /// `source(prev(opposite(h)))` and `source(h)` by `source(prev(h))`
  clockwise
};

namespace internal {
namespace Operators {

// A checked edge rotation: the six halfedges of the hexagon of the two quads, in
// face order starting after h (hex[i] = source(H[i]); hex[0] = target(h),
// hex[3] = source(h)), the first corner s (1 or 2) of the new diagonal
// (hex[s], hex[s + 3]), the new positions of the two old ends hex[0], hex[3], and
// every quad the rotation changes (the two new quads first, then the quads around
// the old ends whose corners move) with its corners before and after.
template <typename PolygonMesh, typename Point>
struct Edge_rotation_plan
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  halfedge_descriptor h;
  std::array<halfedge_descriptor, 6> H;
  std::array<vertex_descriptor, 6> hex;
  int s = 1;
  std::array<Point, 2> end_position; // hex[0], hex[3]
  std::array<bool, 2> end_moves{ { false, false } };
  std::vector<std::array<Point, 4>> old_quads, new_quads;
};

// The relaxed position of an old end x of the rotated edge (other end y): the centroid of
// its neighbours after the rotation (all but y), or false if x is a border or feature vertex.
template <typename PolygonMesh, typename VPM, typename ECM>
bool rotation_end_centroid(typename boost::graph_traits<PolygonMesh>::vertex_descriptor x,
                           typename boost::graph_traits<PolygonMesh>::vertex_descriptor y, const PolygonMesh& pm,
                           const VPM& vpm, const ECM& ecm, typename boost::property_traits<VPM>::value_type& p)
{
  typedef typename boost::property_traits<VPM>::value_type Point;
  if(is_border_vertex(x, pm) || is_feature_vertex(x, pm, ecm)) return false;
  double c[3] = { 0., 0., 0. };
  std::size_t n = 0;
  for(auto k : CGAL::halfedges_around_target(x, pm))
  {
    const auto w = source(k, pm);
    if(w == y) continue;
    const Point& q = get(vpm, w);
    for(int i = 0; i < 3; ++i) c[i] += CGAL::to_double(q[i]);
    ++n;
  }
  if(n == 0) return false;
  p = Point(c[0] / double(n), c[1] / double(n), c[2] / double(n));
  return is_finite_point(p);
}

// The default adjustment of the relaxed end positions of check_rotate_quad_edge(): none.
struct No_rotation_relaxation
{
  template <typename Vertex, typename Point>
  void operator()(Vertex, Point&) const {}
};

// The combinatorial part of a rotation plan: the hexagon of the two quads of h and the
// first corner s of the new diagonal; no end moves.
template <typename PolygonMesh, typename Point>
void rotation_hexagon(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, Rotation_direction dir,
                      const PolygonMesh& pm, Edge_rotation_plan<PolygonMesh, Point>& plan)
{
  plan.h = h;
  plan.H[0] = next(h, pm);
  plan.H[1] = next(plan.H[0], pm);
  plan.H[2] = next(plan.H[1], pm);
  plan.H[3] = next(opposite(h, pm), pm);
  plan.H[4] = next(plan.H[3], pm);
  plan.H[5] = next(plan.H[4], pm);
  for(std::size_t i = 0; i < 6; ++i) plan.hex[i] = source(plan.H[i], pm);
  plan.s = (dir == Rotation_direction::counterclockwise) ? 1 : 2;
  plan.end_moves = { { false, false } };
}

// The combinatorial checks of check_rotate_quad_edge(), which fill the hexagon of `plan`: both
// faces of edge(h) are quads, the edge is neither a border nor a feature edge, the hexagon has
// six distinct vertices, the new diagonal is not an edge yet, neither end becomes a doublet or
// a dangling border vertex, and each new quad has four unique chords. A rotation that passes
// them can be applied with apply_rotate_quad_edge() (without end moves) and reverted with
// revert_rotate_quad_edge() to the same connectivity, whatever the positions.
template <typename PolygonMesh, typename ECM, typename Point>
Operation_result check_rotation_combinatorics(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                              Rotation_direction dir, const PolygonMesh& pm, const ECM& ecm,
                                              Edge_rotation_plan<PolygonMesh, Point>& plan)
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;

  if(h == GTr::null_halfedge())
    return refuse(Operation_status::invalid_input, "rotate_quad_edge: the halfedge is null");
  const halfedge_descriptor h2 = opposite(h, pm);
  if(is_border(h, pm) || is_border(h2, pm))
    return refuse(Operation_status::boundary, "rotate_quad_edge: the edge is on the boundary");
  const face_descriptor f1 = face(h, pm), f2 = face(h2, pm);
  if(f1 == f2)
    return refuse(Operation_status::degenerate, "rotate_quad_edge: the same face is on both sides of the edge");
  if(!is_quad_face(f1, pm) || !is_quad_face(f2, pm))
    return refuse(Operation_status::not_quad, "rotate_quad_edge: a face of the edge is not a quad");
  if(get(ecm, edge(h, pm)))
    return refuse(Operation_status::feature_violation, "rotate_quad_edge: the edge is a feature edge");

  rotation_hexagon(h, dir, pm, plan);
  for(std::size_t i = 0; i < 6; ++i)
    for(std::size_t j = i + 1; j < 6; ++j)
      if(plan.hex[i] == plan.hex[j])
        return refuse(Operation_status::degenerate, "rotate_quad_edge: the two quads share a vertex other than the ends of the edge");
  const std::size_t s = std::size_t(plan.s);
  if(halfedge(plan.hex[s], plan.hex[s + 3], pm).second)
    return refuse(Operation_status::topology_change, "rotate_quad_edge: the new diagonal is already an edge");

  // The ends of the edge lose one edge each: no doublet (interior valence 2) and no border
  // vertex of valence 1 is created.
  for(vertex_descriptor x : { plan.hex[0], plan.hex[3] })
  {
    const std::size_t val = valence(x, pm);
    if(is_border_vertex(x, pm) ? val < 3 : val < 4)
      return refuse(Operation_status::degenerate, "rotate_quad_edge: an end of the edge would become a doublet or dangling");
  }

  // New quads X = (hex[s], hex[s+1], hex[s+2], hex[s+3]) and Y = (hex[s+3], hex[s+4], hex[s+5], hex[s]):
  // four unique chords (their outer neighbours are pairwise distinct).
  for(std::size_t q = 0; q < 2; ++q)
  {
    face_descriptor nb[3];
    for(std::size_t i = 0; i < 3; ++i)
    {
      const halfedge_descriptor o = opposite(plan.H[(s + 3 * q + i) % 6], pm);
      nb[i] = is_border(o, pm) ? GTr::null_face() : face(o, pm);
    }
    for(std::size_t i = 0; i < 3; ++i)
      for(std::size_t j = i + 1; j < 3; ++j)
        if(nb[i] != GTr::null_face() && nb[i] == nb[j])
          return refuse(Operation_status::degenerate, "rotate_quad_edge: a new quad would share two edges with a neighbour");
  }

  return Operation_result();
}

template <typename PolygonMesh, typename VPM, typename ECM, typename GT, typename Relax = No_rotation_relaxation>
Operation_result check_rotate_quad_edge(
    typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, Rotation_direction dir, const PolygonMesh& pm,
    const VPM& vpm, const ECM& ecm, const GT& gt,
    Edge_rotation_plan<PolygonMesh, typename boost::property_traits<VPM>::value_type>& plan,
    const Relax& relax = Relax())
{
  typedef boost::graph_traits<PolygonMesh> GTr;
  typedef typename GTr::halfedge_descriptor halfedge_descriptor;
  typedef typename GTr::vertex_descriptor vertex_descriptor;
  typedef typename GTr::face_descriptor face_descriptor;
  typedef typename boost::property_traits<VPM>::value_type Point;

  const Operation_result c = check_rotation_combinatorics(h, dir, pm, ecm, plan);
  if(!c) return c;
  const halfedge_descriptor h2 = opposite(h, pm);
  const face_descriptor f1 = face(h, pm), f2 = face(h2, pm);
  const std::size_t s = std::size_t(plan.s);

  // Geometry. Each new quad must have positive corners against the reference normals of
  // both replaced quads and against its own; each other quad around a moved end against
  // its own reference normal before and after (exact predicates, no tolerance). The ends
  // are tried at their relaxed positions, then halfway, then in place.
  std::array<double, 3> n1, n2;
  if(!quad_reference_normal(quad_points<VPM>(f1, pm, vpm), n1) ||
     !quad_reference_normal(quad_points<VPM>(f2, pm, vpm), n2))
    return refuse(Operation_status::inversion, "rotate_quad_edge: a replaced quad is degenerate (no reference normal)");
  const vertex_descriptor ends[2] = { plan.hex[0], plan.hex[3] };
  Point relaxed[2];
  bool can_move[2];
  for(std::size_t i = 0; i < 2; ++i)
  {
    can_move[i] = rotation_end_centroid(ends[i], ends[1 - i], pm, vpm, ecm, relaxed[i]);
    if(can_move[i]) relax(ends[i], relaxed[i]);
  }
  const double steps[3] = { 1., 0.5, 0. };
  for(double t : steps)
  {
    if(t > 0. && !can_move[0] && !can_move[1]) continue;
    for(std::size_t i = 0; i < 2; ++i)
    {
      const Point& p = get(vpm, ends[i]);
      plan.end_moves[i] = can_move[i] && t > 0.;
      plan.end_position[i] = plan.end_moves[i]
                                 ? Point(CGAL::to_double(p[0]) + t * (CGAL::to_double(relaxed[i][0]) - CGAL::to_double(p[0])),
                                         CGAL::to_double(p[1]) + t * (CGAL::to_double(relaxed[i][1]) - CGAL::to_double(p[1])),
                                         CGAL::to_double(p[2]) + t * (CGAL::to_double(relaxed[i][2]) - CGAL::to_double(p[2])))
                                 : p;
    }
    auto pos = [&](vertex_descriptor v) -> Point {
      if(v == ends[0]) return plan.end_position[0];
      if(v == ends[1]) return plan.end_position[1];
      return get(vpm, v);
    };
    plan.old_quads.clear();
    plan.new_quads.clear();
    bool valid = true;
    for(std::size_t q = 0; q < 2 && valid; ++q)
    {
      std::array<Point, 4> p;
      for(std::size_t i = 0; i < 4; ++i) p[i] = pos(plan.hex[(s + 3 * q + i) % 6]);
      valid = is_valid_new_quad(p, n1, gt) && is_valid_new_quad(p, n2, gt);
      plan.old_quads.push_back(quad_points<VPM>(q == 0 ? f1 : f2, pm, vpm));
      plan.new_quads.push_back(p);
    }
    for(std::size_t i = 0; i < 2 && valid; ++i)
    {
      if(!plan.end_moves[i]) continue;
      for(halfedge_descriptor k : CGAL::halfedges_around_target(ends[i], pm))
      {
        if(is_border(k, pm)) continue;
        const face_descriptor f = face(k, pm);
        if(f == f1 || f == f2) continue;
        if(i == 1 && plan.end_moves[0])
        {
          bool seen = false; // a quad around both ends is checked once
          for(halfedge_descriptor g : CGAL::halfedges_around_face(k, pm)) seen = seen || target(g, pm) == ends[0];
          if(seen) continue;
        }
        std::array<Point, 4> old_p = quad_points<VPM>(f, pm, vpm), p;
        std::size_t j = 0;
        for(halfedge_descriptor g : CGAL::halfedges_around_face(halfedge(f, pm), pm)) p[j++] = pos(source(g, pm));
        std::array<double, 3> nf;
        if(!quad_reference_normal(old_p, nf) || !is_valid_new_quad(p, nf, gt)) { valid = false; break; }
        plan.old_quads.push_back(old_p);
        plan.new_quads.push_back(p);
      }
    }
    if(valid) return Operation_result();
  }
  return refuse(Operation_status::inversion,
                "rotate_quad_edge: a new or moved quad would not be positively oriented against the replaced quads or itself");
}

// Makes d, k0, k1, k2 the cycle of the face f (and d its halfedge).
template <typename PolygonMesh>
void link_quad(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor d,
               typename boost::graph_traits<PolygonMesh>::halfedge_descriptor k0,
               typename boost::graph_traits<PolygonMesh>::halfedge_descriptor k1,
               typename boost::graph_traits<PolygonMesh>::halfedge_descriptor k2,
               typename boost::graph_traits<PolygonMesh>::face_descriptor f, PolygonMesh& pm)
{
  set_next(d, k0, pm);
  set_next(k0, k1, pm);
  set_next(k1, k2, pm);
  set_next(k2, d, pm);
  for(const auto k : { d, k0, k1, k2 }) set_face(k, f, pm);
  set_halfedge(f, d, pm);
}

// Commits a plan accepted by check_rotate_quad_edge: h becomes hex[s+3] -> hex[s].
template <typename PolygonMesh, typename VPM>
void apply_rotate_quad_edge(const Edge_rotation_plan<PolygonMesh, typename boost::property_traits<VPM>::value_type>& plan,
                            PolygonMesh& pm, VPM vpm)
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  const halfedge_descriptor h = plan.h, h2 = opposite(h, pm);
  const face_descriptor f1 = face(h, pm), f2 = face(h2, pm);
  const std::size_t s = std::size_t(plan.s);
  const auto a = plan.hex[3], b = plan.hex[0];
  // the old ends keep a halfedge that targets them
  if(halfedge(b, pm) == h) set_halfedge(b, plan.H[5], pm);
  if(halfedge(a, pm) == h2) set_halfedge(a, plan.H[2], pm);
  set_target(h, plan.hex[s], pm);
  set_target(h2, plan.hex[s + 3], pm);
  link_quad(h, plan.H[s], plan.H[s + 1], plan.H[s + 2], f1, pm);
  link_quad(h2, plan.H[(s + 3) % 6], plan.H[(s + 4) % 6], plan.H[(s + 5) % 6], f2, pm);
  if(plan.end_moves[0]) put(vpm, b, plan.end_position[0]);
  if(plan.end_moves[1]) put(vpm, a, plan.end_position[1]);
}

// The four vertices whose valences the rotation of edge(h) in direction `dir` changes: the
// ends of the edge, which lose one edge, and the ends of the new diagonal, which gain one.
template <typename PolygonMesh>
void rotation_changed_vertices(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, Rotation_direction dir,
                               const PolygonMesh& pm,
                               std::array<typename boost::graph_traits<PolygonMesh>::vertex_descriptor, 2>& lose,
                               std::array<typename boost::graph_traits<PolygonMesh>::vertex_descriptor, 2>& gain)
{
  const auto g = opposite(h, pm);
  const bool ccw = dir == Rotation_direction::counterclockwise;
  lose = { { target(h, pm), source(h, pm) } };
  gain = { { ccw ? target(next(h, pm), pm) : target(next(next(h, pm), pm), pm),
             ccw ? target(next(g, pm), pm) : target(next(next(g, pm), pm), pm) } };
}

// the other direction
inline Rotation_direction reversed(Rotation_direction dir)
{
  return dir == Rotation_direction::counterclockwise ? Rotation_direction::clockwise : Rotation_direction::counterclockwise;
}

// Undoes the last rotation of edge(h), applied in direction `applied` (h is the
// halfedge that was passed to the rotation): restores the two quads exactly, with the same
// face descriptors and h as it was, without checks and without moving a vertex. The caller
// puts back the positions of the two old ends (the only vertices a rotation moves). Valid
// directly after the rotation, or after operations that were all undone.
template <typename PolygonMesh, typename VPM>
void revert_rotate_quad_edge(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, Rotation_direction applied,
                             PolygonMesh& pm, VPM)
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  const halfedge_descriptor h2 = opposite(h, pm);
  const face_descriptor f1 = face(h, pm), f2 = face(h2, pm);
  // now face(h) is h, H[s], H[s + 1], H[s + 2] and face(h2) is h2, H[s + 3], H[s + 4], H[s + 5]
  // (indices modulo 6) in the hexagon of the rotation, whose H[0] followed h before it
  const std::size_t s = applied == Rotation_direction::counterclockwise ? 1 : 2;
  std::array<halfedge_descriptor, 6> H;
  H[s % 6] = next(h, pm);
  H[(s + 1) % 6] = next(H[s % 6], pm);
  H[(s + 2) % 6] = next(H[(s + 1) % 6], pm);
  H[(s + 3) % 6] = next(h2, pm);
  H[(s + 4) % 6] = next(H[(s + 3) % 6], pm);
  H[(s + 5) % 6] = next(H[(s + 4) % 6], pm);
  // the ends of the diagonal that goes keep a halfedge that targets them (H[i] targets the
  // source of H[i + 1])
  if(halfedge(target(h, pm), pm) == h) set_halfedge(target(h, pm), H[s - 1], pm);
  if(halfedge(target(h2, pm), pm) == h2) set_halfedge(target(h2, pm), H[s + 2], pm);
  set_target(h, source(H[0], pm), pm);
  set_target(h2, source(H[3], pm), pm);
  link_quad(h, H[0], H[1], H[2], f1, pm);
  link_quad(h2, H[3], H[4], H[5], f2, pm);
}

// Change of the valences of the four vertices that a rotation of edge(h) in direction `dir`
// touches (the ends of the edge lose one edge, the ends of the new diagonal gain one):
// `fewer` is the decrease of the number of vertices off their ideal valence (4 inside, 3 on
// the boundary), `closer` the decrease of the sum of squared deviations from it. `valence(v)`
// and `on_border(v)` give the current valence and border flag of a vertex (the Pareto rule
// of `improve_valences_by_edge_rotations()` and of the rotations of qCoarsen).
template <typename PolygonMesh, typename Valence, typename OnBorder>
void rotation_valence_change(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h, Rotation_direction dir,
                             const PolygonMesh& pm, const Valence& valence, const OnBorder& on_border,
                             int& fewer, int& closer)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  std::array<vertex_descriptor, 2> lose, gain;
  rotation_changed_vertices(h, dir, pm, lose, gain);
  fewer = 0;
  closer = 0;
  for(int side = 0; side < 2; ++side)
    for(int i = 0; i < 2; ++i)
    {
      const vertex_descriptor x = side == 0 ? lose[i] : gain[i];
      const int d = int(valence(x)) - (on_border(x) ? 3 : 4);
      const int d2 = d + (side == 0 ? -1 : 1);
      fewer += (d != 0 ? 1 : 0) - (d2 != 0 ? 1 : 0);
      closer += d * d - d2 * d2;
    }
}

// true when (fewer, closer) of rotation_valence_change() is a strict Pareto improvement
inline bool is_valence_improvement(int fewer, int closer)
{
  return fewer >= 0 && closer >= 0 && (fewer > 0 || closer > 0);
}

} // namespace Operators
} // namespace internal

namespace internal {
namespace Operators {

// rotate_quad_edge() with a caller's acceptance test: `accept(plan)` is called on the
// validated plan before the mesh changes; when it returns false, the rotation is refused
// (status degenerate) and the mesh is untouched.
template <typename PolygonMesh, typename NamedParameters, typename Accept>
Operation_result rotate_quad_edge_if(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                     Rotation_direction dir, PolygonMesh& pmesh, const NamedParameters& np,
                                     const Accept& accept)
{
  typedef Operator_parameters<PolygonMesh, NamedParameters> P;
  P prm(pmesh, np);
  Edge_rotation_plan<PolygonMesh, typename boost::property_traits<typename P::VPM>::value_type> plan;
  Operation_result r = check_rotate_quad_edge(h, dir, pmesh, prm.vpm, prm.ecm, prm.gt, plan);
  if(!r) return r;
  if(!accept(static_cast<const decltype(plan)&>(plan)))
    return refuse(Operation_status::degenerate, "rotate_quad_edge: the caller's acceptance test refused the result");
  apply_rotate_quad_edge(plan, pmesh, prm.vpm);
  notify_changed(std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>{ source(h, pmesh), target(h, pmesh) },
                 pmesh, prm.visitor);
  return r;
}

} // namespace Operators
} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * quad edge rotation: the interior edge of `h` between two quads is replaced
 * by the next diagonal of the hexagon the two quads form, in the direction
 * `dir` (see `Rotation_direction`). The number of vertices, edges and faces
 * does not change; the two ends of the edge lose one edge each and the two
 * ends of the new diagonal gain one. It is the connectivity operator of
 * Bozzo et al. 2010 and Tarini et al. 2010 ("Practical quad mesh
 * simplification") that moves and cancels pairs of extraordinary vertices
 * (e.g. two valence-5 ends and a valence-3 vertex of the hexagon become
 * regular) without deleting an element.
 *
 * Placement: an end of the old edge that is interior and not on a feature edge
 * moves to the centroid of its neighbours after the rotation (without the move,
 * an end of valence 4 would become a flat corner of a new quad); the relaxed
 * positions are tried first, then halfway, then the ends in place, and the first
 * geometrically valid choice is applied. No other vertex moves.
 *
 * The operation is transactional: it is validated completely before the mesh
 * is touched, and a refused call leaves the mesh unchanged. It is refused when
 * - `h` is null (`invalid_input`);
 * - the edge is on the boundary (`boundary`);
 * - a face of the edge is not a quad (`not_quad`);
 * - the edge is constrained (`feature_violation`): feature edges are never
 *   rotated; every other edge keeps its constrained flag, so the feature graph
 *   is unchanged;
 * - the same face is on both sides, the two quads share a vertex other than the
 *   ends of the edge, an end of the edge would become a doublet (interior
 *   valence 2) or a border vertex of valence 1, or a new quad would share two
 *   edges with a neighbour (`degenerate`);
 * - the new diagonal is already an edge of the mesh (`topology_change`);
 * - for each of the three placements, a new quad would have a corner triangle that is
 *   not positively oriented against the reference normal of either replaced quad, or
 *   against its own, or another quad around a moved end against its reference normal
 *   before or after the move (`inversion`), with the exact test of the other operators
 *   (`collapse_diagonal()`).
 *
 * The topology, the boundary and the feature graph are unchanged by construction.
 * On success the edge keeps its descriptor (and its constrained flag, `false`): `h`
 * becomes the halfedge from the new `source(h)` to the new `target(h)` with
 * `face(h)` and `face(opposite(h))` kept. The cost is constant (plus the valence
 * of the four vertices involved).
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param h a halfedge of the edge to rotate
 * \param dir the direction of the rotation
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
 *     \cgalParamDescription{a property map with `bool` values marking the feature edges}
 *     \cgalParamDefault{no edge is constrained}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{visitor}
 *     \cgalParamDescription{a visitor with the interface of `Default_operator_visitor`, told the vertices
 *                           of the changed region after a committed operation}
 *     \cgalParamDefault{`Default_operator_visitor()`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns an `Operation_result` that converts to `true` iff the rotation was applied.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Operation_result rotate_quad_edge(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                  Rotation_direction dir, PolygonMesh& pmesh,
                                  const CGAL_NP_CLASS& np = parameters::default_values())
{
  return internal::Operators::rotate_quad_edge_if(h, dir, pmesh, np, [](const auto&) { return true; });
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_ROTATE_QUAD_EDGE_H
