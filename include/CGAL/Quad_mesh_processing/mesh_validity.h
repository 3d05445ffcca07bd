// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_MESH_VALIDITY_H
#define CGAL_QUAD_MESH_PROCESSING_MESH_VALIDITY_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/internal/mesh_indices.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The result of `check_mesh_validity()`: what a polygon mesh is, in the terms
 * the algorithms of this package need.
 *
 * All counts refer to the elements that `vertices()`, `edges()` and `faces()`
 * enumerate (removed elements of a `Surface_mesh` are not counted).
 */
struct Mesh_validity
{
  std::size_t number_of_vertices = 0;       ///< `|V|`
  std::size_t number_of_edges = 0;          ///< `|E|`
  std::size_t number_of_faces = 0;          ///< `|F|`
  std::size_t non_quad_faces = 0;           ///< faces whose degree is not 4
  std::size_t isolated_vertices = 0;        ///< vertices without an incident edge
  std::size_t non_manifold_vertices = 0;    ///< vertices whose incident faces do not form one fan (umbrella)
  std::size_t non_finite_vertices = 0;      ///< vertices with a NaN or infinite coordinate
  std::size_t faces_with_repeated_vertices = 0; ///< faces visiting a vertex twice
  /// quads that do not have four unique dual chords (seed section 4.1): two
  /// of their edges lead to the same neighbouring face, or an edge has the
  /// quad on both sides. On a mesh with boundary, a border edge carries no chord
  /// and is not counted against the quad.
  std::size_t quads_without_four_unique_chords = 0;
  std::size_t boundary_loops = 0;           ///< number of cycles of border halfedges
  std::size_t connected_components = 0;     ///< components of the vertex-edge graph (isolated vertices count)
  long euler_characteristic = 0;            ///< `|V| - |E| + |F|`
  bool combinatorially_valid = true;        ///< result of `CGAL::is_valid_polygon_mesh()`

  /// `true` iff the mesh has no vertex or no face.
  bool is_empty() const { return number_of_vertices == 0 || number_of_faces == 0; }
  /// `true` iff every face is a quadrilateral (and there is at least one).
  bool is_quad_only() const { return number_of_faces > 0 && non_quad_faces == 0; }
  /// `true` iff every vertex has a single fan of faces (edges are manifold by construction of a halfedge graph).
  bool is_manifold() const { return non_manifold_vertices == 0; }
  /// `true` iff every coordinate is finite.
  bool is_finite() const { return non_finite_vertices == 0; }

  /// `true` iff the mesh is what every operator of this package requires:
  /// non-empty, quad-only, manifold, finite, no isolated vertex, no face
  /// with a repeated vertex, every quad with four unique chords.
  bool is_valid_quad_mesh() const
  {
    return combinatorially_valid && !is_empty() && is_quad_only() && is_manifold() && is_finite() &&
           isolated_vertices == 0 && faces_with_repeated_vertices == 0 &&
           quads_without_four_unique_chords == 0;
  }

  /// A one-line description of the first problem that makes
  /// `is_valid_quad_mesh()` false, or an empty string if there is none.
  std::string first_problem() const
  {
    std::ostringstream os;
    if(!combinatorially_valid && non_manifold_vertices > 0) os << non_manifold_vertices << " vertices are non-manifold";
    else if(!combinatorially_valid) os << "the halfedge structure is invalid";
    else if(is_empty()) os << "the mesh is empty (" << number_of_vertices << " vertices, " << number_of_faces << " faces)";
    else if(!is_finite()) os << non_finite_vertices << " vertices have a non-finite coordinate";
    else if(!is_manifold()) os << non_manifold_vertices << " vertices are non-manifold";
    else if(faces_with_repeated_vertices > 0) os << faces_with_repeated_vertices << " faces visit a vertex twice";
    else if(!is_quad_only()) os << non_quad_faces << " faces are not quadrilaterals";
    else if(isolated_vertices > 0) os << isolated_vertices << " vertices are isolated";
    else if(quads_without_four_unique_chords > 0) os << quads_without_four_unique_chords << " quads do not have four unique dual chords";
    return os.str();
  }
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * computes the validity report of `pmesh` in time linear in its size.
 *
 * \tparam PolygonMesh a model of `FaceGraph`
 * \tparam NamedParameters a sequence of \ref bgl_namedparameters "Named Parameters"
 *
 * \param pmesh the polygon mesh
 * \param np optional named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Mesh_validity check_mesh_validity(const PolygonMesh& pmesh,
                                  const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, pmesh));

  Mesh_validity r;
  r.combinatorially_valid = CGAL::is_valid_polygon_mesh(pmesh, false);
  if(!r.combinatorially_valid)
  {
    // CGAL's validity test also fails on a vertex with several fans of faces;
    // tell that case apart with traversals bounded by the number of halfedges.
    const std::size_t cap = static_cast<std::size_t>(std::distance(halfedges(pmesh).begin(), halfedges(pmesh).end()));
    auto incoming = get(CGAL::dynamic_vertex_property_t<std::size_t>(), pmesh);
    for(auto v : vertices(pmesh)) put(incoming, v, 0);
    for(halfedge_descriptor h : halfedges(pmesh))
      if(target(h, pmesh) != GT::null_vertex())
        put(incoming, target(h, pmesh), get(incoming, target(h, pmesh)) + 1);
    for(auto v : vertices(pmesh))
    {
      const halfedge_descriptor h0 = halfedge(v, pmesh);
      if(h0 == GT::null_halfedge() || target(h0, pmesh) != v) continue;
      std::size_t fan = 0;
      halfedge_descriptor h = h0;
      do { ++fan; h = opposite(next(h, pmesh), pmesh); } while(h != h0 && fan <= cap && target(h, pmesh) == v);
      if(h == h0 && fan < get(incoming, v)) ++r.non_manifold_vertices;
    }
    return r; // nothing else can be trusted
  }

  // Dynamic property maps work on every model of FaceGraph (Surface_mesh, Polyhedron_3 without ids, ...).
  auto vid = get(CGAL::dynamic_vertex_property_t<std::size_t>(), pmesh);
  auto incoming = get(CGAL::dynamic_vertex_property_t<std::size_t>(), pmesh);
  auto seen = get(CGAL::dynamic_halfedge_property_t<bool>(), pmesh);

  std::size_t nv = 0;
  for(auto v : vertices(pmesh)) { put(vid, v, nv++); put(incoming, v, 0); }
  r.number_of_vertices = nv;
  for(halfedge_descriptor h : halfedges(pmesh))
  {
    put(seen, h, false);
    put(incoming, target(h, pmesh), get(incoming, target(h, pmesh)) + 1);
  }
  r.number_of_edges = static_cast<std::size_t>(std::distance(edges(pmesh).begin(), edges(pmesh).end()));
  r.number_of_faces = static_cast<std::size_t>(std::distance(faces(pmesh).begin(), faces(pmesh).end()));
  r.euler_characteristic = static_cast<long>(r.number_of_vertices) - static_cast<long>(r.number_of_edges) +
                           static_cast<long>(r.number_of_faces);

  internal::Union_find uf(nv);
  for(auto e : edges(pmesh))
    uf.unite(get(vid, source(e, pmesh)), get(vid, target(e, pmesh)));

  for(auto v : vertices(pmesh))
  {
    if(!internal::is_finite_point(get(vpm, v))) ++r.non_finite_vertices;
    if(halfedge(v, pmesh) == GT::null_halfedge()) { ++r.isolated_vertices; continue; }
    if(internal::vertex_valence(v, pmesh) != get(incoming, v)) ++r.non_manifold_vertices;
  }
  for(auto v : vertices(pmesh))
    if(uf.find(get(vid, v)) == get(vid, v)) ++r.connected_components;

  for(halfedge_descriptor h : halfedges(pmesh))
  {
    if(!is_border(h, pmesh) || get(seen, h)) continue;
    ++r.boundary_loops;
    for(halfedge_descriptor hh : CGAL::halfedges_around_face(h, pmesh)) put(seen, hh, true);
  }

  for(auto f : faces(pmesh))
  {
    std::vector<typename GT::vertex_descriptor> corners;
    std::vector<typename GT::face_descriptor> neighbours;
    bool self_adjacent = false;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh))
    {
      corners.push_back(target(h, pmesh));
      auto g = face(opposite(h, pmesh), pmesh);
      if(g == f) self_adjacent = true;
      else if(g != GT::null_face()) neighbours.push_back(g);
    }
    bool repeated = false;
    for(std::size_t i = 0; i < corners.size(); ++i)
      for(std::size_t j = i + 1; j < corners.size(); ++j)
        if(corners[i] == corners[j]) repeated = true;
    if(repeated) ++r.faces_with_repeated_vertices;
    if(corners.size() != 4) { ++r.non_quad_faces; continue; }
    bool shared = false;
    for(std::size_t i = 0; i < neighbours.size(); ++i)
      for(std::size_t j = i + 1; j < neighbours.size(); ++j)
        if(neighbours[i] == neighbours[j]) shared = true;
    if(shared || self_adjacent) ++r.quads_without_four_unique_chords;
  }
  return r;
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * returns `check_mesh_validity(pmesh, np).is_valid_quad_mesh()`.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
bool is_valid_quad_mesh(const PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  return check_mesh_validity(pmesh, np).is_valid_quad_mesh();
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * throws `Bad_input_error` naming the first problem if `pmesh` is not a
 * valid quad mesh in the sense of `Mesh_validity::is_valid_quad_mesh()`.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
void require_valid_quad_mesh(const PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  const Mesh_validity r = check_mesh_validity(pmesh, np);
  if(r.is_valid_quad_mesh()) return;
  Bad_input_error::Reason reason = Bad_input_error::INVALID;
  if(!r.combinatorially_valid) reason = r.non_manifold_vertices > 0 ? Bad_input_error::NON_MANIFOLD : Bad_input_error::INVALID;
  else if(r.is_empty()) reason = Bad_input_error::EMPTY;
  else if(!r.is_finite()) reason = Bad_input_error::NON_FINITE;
  else if(!r.is_manifold()) reason = Bad_input_error::NON_MANIFOLD;
  else if(r.faces_with_repeated_vertices > 0) reason = Bad_input_error::DEGENERATE;
  else if(!r.is_quad_only()) reason = Bad_input_error::NOT_QUAD;
  else reason = Bad_input_error::DEGENERATE;
  throw Bad_input_error(reason, "not a valid quad mesh: " + r.first_problem());
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_MESH_VALIDITY_H
