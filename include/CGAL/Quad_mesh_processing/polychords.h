// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_POLYCHORDS_H
#define CGAL_QUAD_MESH_PROCESSING_POLYCHORDS_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/internal/mesh_indices.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <cstddef>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * A polychord of a quad mesh (seed section 4.1): the class of edges under the
 * relation "opposite edges of one quad", traversed as a sequence of quads.
 *
 * Conventions, for `n = faces.size()`:
 * - `face(halfedges[i]) == faces[i]` for `i < n`, and `halfedges[i+1]` is
 *   `opposite(next(next(halfedges[i])))`: the polychord enters `faces[i]`
 *   through `halfedges[i]` and leaves it through the opposite edge;
 * - closed polychord: `halfedges.size() == n`, and leaving `faces[n-1]`
 *   leads back to `halfedges[0]`;
 * - open polychord (meshes with boundary): `halfedges.size() == n + 1`,
 *   `opposite(halfedges[0])` and `halfedges[n]` are border halfedges.
 *
 * A self-intersecting polychord passes twice through some quad (once through
 * each pair of opposite edges); such a quad appears twice in `faces`.
 * A self-adjacent polychord has two of its quads sharing an edge that the
 * polychord does not cross (its two "sides" touch).
 */
template <typename PolygonMesh>
struct Polychord
{
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;

  std::vector<halfedge_descriptor> halfedges; ///< the crossed edges, in order (see the conventions above)
  std::vector<face_descriptor> faces;         ///< the quads, in order; a quad of a self-intersection appears twice
  bool is_closed = false;                     ///< `true` for a loop, `false` for a boundary-to-boundary strip
  bool is_self_intersecting = false;          ///< some quad is crossed twice
  bool is_self_adjacent = false;              ///< two quads of the polychord share an uncrossed edge

  /// number of quads traversed (a quad crossed twice counts twice).
  std::size_t number_of_faces() const { return faces.size(); }
  /// number of crossed edges (all distinct).
  std::size_t number_of_edges() const { return halfedges.size(); }
};

namespace internal {

// Follows the polychord of edge(h). Throws Bad_input_error on a non-quad face.
template <typename PolygonMesh>
void trace_polychord(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                     const PolygonMesh& pm, Polychord<PolygonMesh>& p)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  p.halfedges.clear();
  p.faces.clear();
  p.is_closed = p.is_self_intersecting = p.is_self_adjacent = false;

  auto require_quad = [&pm](halfedge_descriptor x) {
    if(face_degree(x, pm) != 4)
      throw Bad_input_error(Bad_input_error::NOT_QUAD, "polychord: the traversal reached a face that is not a quad");
  };

  if(is_border(h, pm)) h = opposite(h, pm);
  if(is_border(h, pm))
    throw Bad_input_error(Bad_input_error::INVALID, "polychord: the edge has no incident face");

  const halfedge_descriptor h0 = h;
  halfedge_descriptor cur = h0;
  for(;;)
  {
    p.halfedges.push_back(cur);
    if(is_border(cur, pm)) break; // open end
    require_quad(cur);
    p.faces.push_back(face(cur, pm));
    cur = opposite(next(next(cur, pm), pm), pm);
    if(cur == h0) { p.is_closed = true; break; }
  }
  if(p.is_closed) return;

  // Open: walk backwards from the other side of h0 and prepend.
  std::vector<halfedge_descriptor> back_h; // opposite(b_i), i = 1..m (in reverse order at the end)
  std::vector<typename GT::face_descriptor> back_f;
  halfedge_descriptor b = opposite(h0, pm);
  while(!is_border(b, pm))
  {
    require_quad(b);
    back_f.push_back(face(b, pm));
    b = opposite(next(next(b, pm), pm), pm);
    back_h.push_back(opposite(b, pm));
  }
  if(!back_f.empty())
  {
    std::vector<halfedge_descriptor> hs(back_h.rbegin(), back_h.rend());
    hs.insert(hs.end(), p.halfedges.begin(), p.halfedges.end());
    std::vector<typename GT::face_descriptor> fs(back_f.rbegin(), back_f.rend());
    fs.insert(fs.end(), p.faces.begin(), p.faces.end());
    p.halfedges.swap(hs);
    p.faces.swap(fs);
  }
}

// Sets the self-intersection and self-adjacency flags in O(size of p) expected time.
template <typename PolygonMesh>
void compute_polychord_flags(const PolygonMesh& pm, Polychord<PolygonMesh>& p)
{
  typedef boost::graph_traits<PolygonMesh> GT;
  std::unordered_set<typename GT::face_descriptor> fset;
  std::unordered_set<typename GT::edge_descriptor> eset;
  fset.reserve(2 * p.faces.size());
  eset.reserve(2 * p.halfedges.size());
  for(auto f : p.faces)
    if(!fset.insert(f).second) p.is_self_intersecting = true;
  for(auto h : p.halfedges) eset.insert(edge(h, pm));

  for(std::size_t i = 0; i < p.faces.size() && !p.is_self_adjacent; ++i)
  {
    // the two side edges of faces[i] with respect to this crossing
    const auto h = p.halfedges[i];
    for(auto s : { next(h, pm), prev(h, pm) })
    {
      if(eset.count(edge(s, pm))) continue; // crossed by the polychord elsewhere
      const auto g = face(opposite(s, pm), pm);
      if(g != GT::null_face() && fset.count(g)) { p.is_self_adjacent = true; break; }
    }
  }
}

} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * returns the polychord crossing `edge(h, pmesh)`, with its flags, in time
 * linear in its length (expected, hashing is used for the flags).
 *
 * When `edge(h)` is interior, the polychord is oriented so that it enters
 * `face(h)` through `h`; when it is a border edge, `h` may be either
 * halfedge.
 *
 * \tparam PolygonMesh a model of `FaceGraph`
 * \throws Bad_input_error if the traversal meets a face that is not a quad.
 */
template <typename PolygonMesh>
Polychord<PolygonMesh> polychord(typename boost::graph_traits<PolygonMesh>::halfedge_descriptor h,
                                 const PolygonMesh& pmesh)
{
  Polychord<PolygonMesh> p;
  internal::trace_polychord(h, pmesh, p);
  internal::compute_polychord_flags(pmesh, p);
  return p;
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * enumerates every polychord of the quad mesh `pmesh` exactly once, writes
 * each as a `Polychord<PolygonMesh>` to `out`, and returns the iterator past
 * the last one written. Linear (expected) time in the size of the mesh.
 *
 * The polychords are enumerated in the order of their first edge in
 * `edges(pmesh)`, so the result is deterministic.
 *
 * \tparam PolygonMesh a model of `FaceGraph`
 * \tparam OutputIterator an output iterator accepting `Polychord<PolygonMesh>`
 * \throws Bad_input_error if `pmesh` has a face that is not a quad.
 */
template <typename PolygonMesh, typename OutputIterator>
OutputIterator polychords(const PolygonMesh& pmesh, OutputIterator out)
{
  for(auto f : faces(pmesh))
    if(internal::face_degree(halfedge(f, pmesh), pmesh) != 4)
      throw Bad_input_error(Bad_input_error::NOT_QUAD, "polychords: the mesh has a face that is not a quad");

  // Stamps (polychord number + 1) on faces and edges make the flags O(length):
  // no hashing, one pass to stamp and one to test.
  auto edge_stamp = get(CGAL::dynamic_edge_property_t<std::size_t>(), pmesh);
  auto face_stamp = get(CGAL::dynamic_face_property_t<std::size_t>(), pmesh);
  for(auto e : edges(pmesh)) put(edge_stamp, e, 0);
  for(auto f : faces(pmesh)) put(face_stamp, f, 0);
  std::size_t k = 0;
  for(auto e : edges(pmesh))
  {
    if(get(edge_stamp, e) != 0) continue;
    ++k;
    Polychord<PolygonMesh> p;
    internal::trace_polychord(halfedge(e, pmesh), pmesh, p);
    for(auto h : p.halfedges) put(edge_stamp, edge(h, pmesh), k);
    for(auto f : p.faces)
    {
      if(get(face_stamp, f) == k) p.is_self_intersecting = true;
      put(face_stamp, f, k);
    }
    for(std::size_t i = 0; i < p.faces.size() && !p.is_self_adjacent; ++i)
    {
      const auto h = p.halfedges[i];
      for(auto sd : { next(h, pmesh), prev(h, pmesh) })
      {
        if(get(edge_stamp, edge(sd, pmesh)) == k) continue; // crossed by the polychord
        const auto g = face(opposite(sd, pmesh), pmesh);
        if(g != boost::graph_traits<PolygonMesh>::null_face() && get(face_stamp, g) == k) { p.is_self_adjacent = true; break; }
      }
    }
    *out++ = std::move(p);
  }
  return out;
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * writes into `polychord_id` (a writable property map from edges to
 * `std::size_t`) the index of the polychord of each edge, numbered as
 * `polychords()` enumerates them, and returns the number of polychords.
 *
 * \throws Bad_input_error if `pmesh` has a face that is not a quad.
 */
template <typename PolygonMesh, typename EdgeIdMap>
std::size_t label_polychords(const PolygonMesh& pmesh, EdgeIdMap polychord_id)
{
  std::size_t count = 0;
  auto done = get(CGAL::dynamic_edge_property_t<bool>(), pmesh);
  for(auto e : edges(pmesh)) put(done, e, false);
  Polychord<PolygonMesh> p;
  for(auto f : faces(pmesh))
    if(internal::face_degree(halfedge(f, pmesh), pmesh) != 4)
      throw Bad_input_error(Bad_input_error::NOT_QUAD, "label_polychords: the mesh has a face that is not a quad");
  for(auto e : edges(pmesh))
  {
    if(get(done, e)) continue;
    internal::trace_polychord(halfedge(e, pmesh), pmesh, p);
    for(auto h : p.halfedges)
    {
      put(done, edge(h, pmesh), true);
      put(polychord_id, edge(h, pmesh), count);
    }
    ++count;
  }
  return count;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_POLYCHORDS_H
