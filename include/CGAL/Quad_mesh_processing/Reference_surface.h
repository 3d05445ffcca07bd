// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_REFERENCE_SURFACE_H
#define CGAL_QUAD_MESH_PROCESSING_REFERENCE_SURFACE_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Intersections_3/Bbox_3_Sphere_3.h>
#include <CGAL/Bbox_3.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/Quad_mesh_processing/internal/quad_triangulation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {

// AABB-tree traversal traits of Reference_surface::is_within(): is some primitive within the
// closed ball? Stops at the first one; visits only the nodes whose box meets the ball.
template <typename AABBTraits>
class Within_distance_traits
{
  typedef typename AABBTraits::Point_3 Point;
  typedef typename AABBTraits::Sphere_3 Sphere;
  typedef typename AABBTraits::Primitive Primitive;
  typedef CGAL::AABB_node<AABBTraits> Node;

public:
  Within_distance_traits(const Sphere& ball, const AABBTraits& traits)
    : ball_(ball), traits_(traits), cx_(CGAL::to_double(ball.center().x())), cy_(CGAL::to_double(ball.center().y())),
      cz_(CGAL::to_double(ball.center().z())), r2_(CGAL::to_double(ball.squared_radius()))
  {}
  bool go_further() const { return !found_; }
  void intersection(const Point&, const Primitive& pr)
  {
    const auto t = CGAL::internal::Primitive_helper<AABBTraits>::get_datum(pr, traits_);
    if(CGAL::squared_distance(ball_.center(), t) <= ball_.squared_radius())
    {
      found_ = true;
      triangle_ = t;
    }
  }
  // the squared distance from the center to the box, in double precision (a measurement: the
  // filtered predicate CGAL::do_intersect(Sphere_3, Bbox_3) cost most of the traversal)
  bool do_intersect(const Point&, const Node& node) const
  {
    const CGAL::Bbox_3& b = node.bbox();
    auto gap = [](double c, double lo, double hi) { return c < lo ? lo - c : (c > hi ? c - hi : 0.); };
    const double dx = gap(cx_, b.xmin(), b.xmax()), dy = gap(cy_, b.ymin(), b.ymax()), dz = gap(cz_, b.zmin(), b.zmax());
    return dx * dx + dy * dy + dz * dz <= r2_;
  }
  bool is_found() const { return found_; }
  // the primitive's datum within the ball (when is_found())
  const typename AABBTraits::Primitive::Datum& found() const { return triangle_; }

private:
  Sphere ball_;
  typename AABBTraits::Primitive::Datum triangle_;
  const AABBTraits& traits_;
  double cx_, cy_, cz_, r2_;
  bool found_ = false;
};

} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The surface that simplification and remeshing keep their vertices on: a
 * triangulated copy of an input polygon mesh in a `CGAL::AABB_tree`
 * (closest-point queries), and an `AABB_tree` of the *curves* of the
 * input, its feature edges (when given) and its border edges, as segments, so
 * that vertices on features and on the boundary are projected onto the
 * input's curves (seed sections 4.2.4.3, 4.5).
 *
 * The copy makes the object independent of the input's lifetime and type.
 *
 * \tparam Kernel a CGAL kernel (default: `Exact_predicates_inexact_constructions_kernel`)
 */
template <typename Kernel>
class Reference_surface
{
public:
  typedef typename Kernel::Point_3 Point_3;
  typedef typename Kernel::Segment_3 Segment_3;
  typedef CGAL::Surface_mesh<Point_3> Triangle_mesh;

private:
  typedef CGAL::AABB_face_graph_triangle_primitive<Triangle_mesh> Tri_primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Tri_primitive>> Tri_tree;
  typedef typename std::vector<Segment_3>::const_iterator Seg_iterator;
  typedef CGAL::AABB_segment_primitive<Kernel, Seg_iterator> Seg_primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Seg_primitive>> Seg_tree;
  typedef CGAL::Search_traits_3<Kernel> Point_traits;
  typedef CGAL::Kd_tree<Point_traits> Point_tree;

public:
  /*!
   * builds the reference from `pmesh` (any polygon mesh, triangulated in the copy).
   * Named parameters: `vertex_point_map`, `edge_is_constrained_map` (the feature
   * edges of `pmesh`; their segments form the feature reference).
   * \throws Bad_input_error if `pmesh` is empty or has a non-finite coordinate.
   */
  template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
  explicit Reference_surface(const PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
    : Reference_surface(copy_of(pmesh, np))
  {}

  /// \cond SKIP_IN_MANUAL
  // The two steps of the constructor above: copy_of() copies the mesh (not yet triangulated)
  // and its curves, the constructor from the copy triangulates it and builds the trees. The
  // second step can run on another thread while the input changes: the same object.
  struct Copy
  {
    std::unique_ptr<Triangle_mesh> mesh;
    std::vector<Segment_3> segments;
  };
  template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
  static Copy copy_of(const PolygonMesh& pmesh, const CGAL_NP_CLASS& np = parameters::default_values())
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    const Mesh_validity r = check_mesh_validity(pmesh, np);
    if(r.is_empty()) throw Bad_input_error(Bad_input_error::EMPTY, "Reference_surface: the mesh is empty");
    if(!r.is_finite()) throw Bad_input_error(Bad_input_error::NON_FINITE, "Reference_surface: non-finite coordinate");
    auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, pmesh));
    auto ecm = choose_parameter(get_parameter(np, internal_np::edge_is_constrained),
                                CGAL::Constant_property_map<typename boost::graph_traits<PolygonMesh>::edge_descriptor, bool>(false));
    Copy c;
    c.mesh.reset(new Triangle_mesh());
    for(auto e : edges(pmesh))
      if(get(ecm, e) || CGAL::is_border(e, pmesh))
      {
        const auto& a = get(vpm, source(e, pmesh));
        const auto& b = get(vpm, target(e, pmesh));
        c.segments.push_back(Segment_3(Point_3(CGAL::to_double(a.x()), CGAL::to_double(a.y()), CGAL::to_double(a.z())),
                                       Point_3(CGAL::to_double(b.x()), CGAL::to_double(b.y()), CGAL::to_double(b.z()))));
      }
    CGAL::copy_face_graph(pmesh, *c.mesh, parameters::vertex_point_map(vpm));
    return c;
  }
  explicit Reference_surface(Copy&& c) : mesh_(std::move(c.mesh)), segments_(std::move(c.segments))
  {
    if(!CGAL::is_triangle_mesh(*mesh_)) internal::triangulate_quads_consistently(*mesh_);
    tri_tree_.reset(new Tri_tree(faces(*mesh_).first, faces(*mesh_).second, *mesh_));
    tri_tree_->accelerate_distance_queries();
    // the vertices, for vertices_within() (built now: queries may come from several threads)
    point_tree_.reset(new Point_tree(mesh_->points().begin(), mesh_->points().end()));
    point_tree_->build();
    const CGAL::Bbox_3 box = CGAL::bbox_3(mesh_->points().begin(), mesh_->points().end());
    diagonal_ = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                          CGAL::square(box.zmax() - box.zmin()));
    if(!segments_.empty())
    {
      seg_tree_.reset(new Seg_tree(segments_.begin(), segments_.end()));
      seg_tree_->accelerate_distance_queries();
    }
  }
  /// \endcond

  /// the closest point of the reference surface to `p`.
  Point_3 project(const Point_3& p) const { return tri_tree_->closest_point(p); }

  /// `true` iff the input has feature or border edges.
  bool has_features() const { return seg_tree_ != nullptr; }

  /// the closest point of the reference curves (feature and border edges) to `p` (`p` itself if there is none).
  Point_3 project_to_features(const Point_3& p) const { return seg_tree_ ? seg_tree_->closest_point(p) : p; }

  /// squared distance from `p` to the reference surface.
  double squared_distance(const Point_3& p) const { return CGAL::to_double(tri_tree_->squared_distance(p)); }

  /*!
   * `true` iff the distance from `p` to the reference surface is at most `r`, in double
   * precision (a bound for error measurements, not a predicate). Cheaper than
   * `squared_distance()` when the answer is `true`: the traversal stops at the first triangle
   * within `r` and visits only boxes within `r`. `false` for a negative or NaN `r`.
   */
  bool is_within(const Point_3& p, double r) const
  {
    std::optional<typename Kernel::Triangle_3> no_hint;
    return is_within(p, r, no_hint);
  }

  /*!
   * `is_within(p, r)` with a hint, for many queries at nearby points: `true` at once if `p` is
   * within `r` of the triangle `hint` holds; otherwise the traversal, which puts the triangle it
   * finds, if any, into `hint` (empty at the first query).
   */
  bool is_within(const Point_3& p, double r, std::optional<typename Kernel::Triangle_3>& hint) const
  {
    if(!(r >= 0.)) return false;
    const double r2 = r * r;
    if(hint && CGAL::to_double(CGAL::squared_distance(p, *hint)) <= r2) return true;
    typedef typename Tri_tree::AABB_traits Traits;
    internal::Within_distance_traits<Traits> traits(typename Traits::Sphere_3(p, typename Kernel::FT(r2)), tri_tree_->traits());
    tri_tree_->traversal(p, traits);
    if(traits.is_found()) hint = traits.found();
    return traits.is_found();
  }

  /// appends to `out` the vertices of the reference within distance `r` of `p`.
  void vertices_within(const Point_3& p, double r, std::vector<Point_3>& out) const
  {
    if(!(r >= 0.)) return;
    point_tree_->search(std::back_inserter(out), CGAL::Fuzzy_sphere<Point_traits>(p, typename Kernel::FT(r)));
  }

  /// the length of the diagonal of the bounding box of the reference (`d_B`).
  double bbox_diagonal() const { return diagonal_; }

  /// the triangulated copy.
  const Triangle_mesh& mesh() const { return *mesh_; }

  /// the curve segments (feature and border edges).
  const std::vector<Segment_3>& feature_segments() const { return segments_; }

private:
  std::unique_ptr<Triangle_mesh> mesh_;
  std::vector<Segment_3> segments_;
  std::unique_ptr<Tri_tree> tri_tree_;
  std::unique_ptr<Seg_tree> seg_tree_;
  std::unique_ptr<Point_tree> point_tree_;
  double diagonal_ = 0.;
};

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_REFERENCE_SURFACE_H
