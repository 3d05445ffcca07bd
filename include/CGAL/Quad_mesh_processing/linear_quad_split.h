// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_LINEAR_QUAD_SPLIT_H
#define CGAL_QUAD_MESH_PROCESSING_LINEAR_QUAD_SPLIT_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/internal/mesh_indices.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * splits every face of `pmesh` into quadrilaterals: one Catmull-Clark split
 * step without smoothing (seed section 4.5). Each edge gets a vertex at its
 * midpoint, each face of degree `d` a vertex at the average of its corners,
 * and the face is replaced by `d` quads (corner, edge point, face point,
 * edge point). Original vertices keep their descriptors and positions.
 * Works on closed meshes and on meshes with boundary; the result is
 * quad-only with the same topology.
 *
 * \tparam PolygonMesh a model of `MutableFaceGraph`
 * \param pmesh the polygon mesh, modified in place
 * \param np optional named parameters among the ones listed below
 *
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 *   \cgalParamNBegin{edge_is_constrained_map}
 *     \cgalParamDescription{a read-write property map from edges to `bool` marking feature edges; both
 *                           halves of a split feature edge are marked, the new interior edges are not}
 *     \cgalParamDefault{no edge is marked}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 *
 * \returns the number of quads created.
 * \throws Bad_input_error if `pmesh` has a face of degree less than 3.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
std::size_t linear_quad_split(PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  typedef boost::graph_traits<PolygonMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;

  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_property_map(CGAL::vertex_point, pmesh));
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
  auto ecm = choose_parameter(get_parameter(np, internal_np::edge_is_constrained),
                              CGAL::Constant_property_map<edge_descriptor, bool>(false));
  constexpr bool has_ecm = !is_default_parameter<CGAL_NP_CLASS, internal_np::edge_is_constrained_t>::value;

  std::vector<face_descriptor> original_faces;
  std::vector<vertex_descriptor> anchor;  // a corner of each face, to find it back after the edge splits
  std::vector<Point> centroid;
  for(face_descriptor f : faces(pmesh))
  {
    double c[3] = { 0., 0., 0. };
    std::size_t d = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh))
    {
      const Point& p = get(vpm, target(h, pmesh));
      c[0] += CGAL::to_double(p.x()); c[1] += CGAL::to_double(p.y()); c[2] += CGAL::to_double(p.z());
      ++d;
    }
    if(d < 3)
      throw Bad_input_error(Bad_input_error::DEGENERATE, "linear_quad_split: a face has fewer than 3 vertices");
    original_faces.push_back(f);
    anchor.push_back(target(halfedge(f, pmesh), pmesh));
    centroid.push_back(Point(c[0] / double(d), c[1] / double(d), c[2] / double(d)));
  }

  std::vector<edge_descriptor> original_edges(edges(pmesh).begin(), edges(pmesh).end());
  for(edge_descriptor e : original_edges)
  {
    const halfedge_descriptor h = halfedge(e, pmesh);
    const Point a = get(vpm, source(h, pmesh)); // copies: adding a vertex may reallocate the point storage
    const Point b = get(vpm, target(h, pmesh));
    const bool constrained = has_ecm ? bool(get(ecm, e)) : false;
    const halfedge_descriptor hnew = CGAL::Euler::split_edge(h, pmesh);
    put(vpm, target(hnew, pmesh), CGAL::midpoint(a, b));
    if(has_ecm)
    {
      put(ecm, edge(hnew, pmesh), constrained);
      put(ecm, edge(h, pmesh), constrained);
    }
  }

  std::size_t created = 0;
  std::vector<halfedge_descriptor> spokes;
  for(std::size_t i = 0; i < original_faces.size(); ++i)
  {
    const face_descriptor f = original_faces[i];
    halfedge_descriptor hv = halfedge(f, pmesh);
    while(target(hv, pmesh) != anchor[i]) hv = next(hv, pmesh);
    // The face now alternates original corners and edge points; hv ends at a corner.
    const halfedge_descriptor hc = CGAL::Euler::add_center_vertex(hv, pmesh); // source(hc) is the corner
    put(vpm, target(hc, pmesh), centroid[i]);
    if(has_ecm)
      for(halfedge_descriptor s : CGAL::halfedges_around_target(hc, pmesh))
        put(ecm, edge(s, pmesh), false);
    spokes.clear();
    bool from_corner = true;
    for(halfedge_descriptor s : CGAL::halfedges_around_target(hc, pmesh))
    {
      if(from_corner) spokes.push_back(s);
      from_corner = !from_corner;
    }
    for(halfedge_descriptor s : spokes) CGAL::Euler::join_face(s, pmesh);
    created += spokes.size();
  }
  return created;
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_LINEAR_QUAD_SPLIT_H
