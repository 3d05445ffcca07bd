// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_CURVATURE_ATTRIBUTES_H
#define CGAL_QUAD_MESH_PROCESSING_CURVATURE_ATTRIBUTES_H

#include <CGAL/Quad_mesh_processing/Bad_input_error.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/property_map.h>
#include <CGAL/for_each.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * Principal curvatures and directions at a point, as estimated by
 * `estimate_principal_curvatures()`: `k_max >= k_min`, `d_max` and `d_min`
 * unit tangent directions, `normal` the unit normal oriented like the mesh.
 * `valid` is `false` when the fitting failed (too few or degenerate neighbours).
 */
struct Principal_curvatures
{
  double k_max = 0., k_min = 0.;
  std::array<double, 3> d_max{ { 1., 0., 0. } }, d_min{ { 0., 1., 0. } }, normal{ { 0., 0., 1. } };
  bool valid = false;
};

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * estimates the principal curvatures of `pmesh` at every vertex with
 * `CGAL::Monge_via_jet_fitting` (Monge degree 2, jet degree 4 when `neighbors >= 15`,
 * 2 otherwise) on the
 * `neighbors` nearest vertices (kd-tree `Orthogonal_k_neighbor_search`),
 * and writes them to `curvatures`, a writable property map from vertices to
 * `Principal_curvatures`. The normal is oriented by the vertex's incident
 * faces (sum of the corner cross products), and the directions follow it.
 *
 * \tparam PolygonMesh a model of `FaceGraph`
 * \param neighbors number of neighbours of the fitting, at least 6 (default 24)
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`} \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
 * \cgalNamedParamsEnd
 * \throws Bad_input_error if the mesh has fewer than `neighbors` vertices or `neighbors < 6`.
 */
namespace internal {
namespace Curvature {

// Principal curvatures at the vertices `vs[at[j]]` (all of `vs` when `at` is empty), written to
// `out[j]`: one kd-tree of all the vertices, the `neighbors` nearest ones of each query vertex,
// a Monge fit of degree 2 on a jet of degree `jet_degree`. The queries are independent and run
// in parallel when TBB is available; the results do not depend on the number of threads.
template <typename PolygonMesh, typename VPM, typename Kernel>
void estimate(const PolygonMesh& pmesh, const VPM& vpm,
              const std::vector<typename boost::graph_traits<PolygonMesh>::vertex_descriptor>& vs,
              const std::vector<std::size_t>& at, std::size_t neighbors, std::size_t jet_degree,
              std::vector<Principal_curvatures>& out)
{
  typedef typename Kernel::Point_3 Point_3;
  std::vector<Point_3> pts;
  pts.reserve(vs.size());
  for(auto v : vs)
  {
    const auto p = get(vpm, v);
    pts.push_back(Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())));
  }
  typedef CGAL::Search_traits_3<Kernel> Base_traits;
  typedef typename CGAL::Pointer_property_map<Point_3>::const_type Point_map;
  typedef CGAL::Search_traits_adapter<std::size_t, Point_map, Base_traits> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typedef typename Search::Tree Tree;
  typedef typename Search::Distance Distance;
  std::vector<std::size_t> ids(pts.size());
  for(std::size_t i = 0; i < ids.size(); ++i) ids[i] = i;
  const Point_map ppm = CGAL::make_property_map(static_cast<const std::vector<Point_3>&>(pts));
  Tree tree(ids.begin(), ids.end(), typename Tree::Splitter(), Traits(ppm));
  tree.build();
  const Distance dist(ppm);

  const std::size_t n = at.empty() ? vs.size() : at.size();
  out.assign(n, Principal_curvatures());
  std::vector<std::size_t> jobs(n);
  for(std::size_t j = 0; j < n; ++j) jobs[j] = j;
  typedef CGAL::Monge_via_jet_fitting<Kernel> Monge;
  CGAL::for_each<CGAL::Parallel_if_available_tag>(jobs, [&](std::size_t j) -> bool {
    const std::size_t i = at.empty() ? j : at[j];
    Principal_curvatures pc;
    // orientation from the incident faces
    double nrm[3] = { 0., 0., 0. };
    const auto p = get(vpm, vs[i]);
    for(auto h : CGAL::halfedges_around_target(vs[i], pmesh))
    {
      if(is_border(h, pmesh)) continue;
      const auto q = get(vpm, source(h, pmesh));
      const auto r = get(vpm, target(next(h, pmesh), pmesh));
      const double u[3] = { CGAL::to_double(r.x()) - CGAL::to_double(p.x()), CGAL::to_double(r.y()) - CGAL::to_double(p.y()), CGAL::to_double(r.z()) - CGAL::to_double(p.z()) };
      const double w[3] = { CGAL::to_double(q.x()) - CGAL::to_double(p.x()), CGAL::to_double(q.y()) - CGAL::to_double(p.y()), CGAL::to_double(q.z()) - CGAL::to_double(p.z()) };
      nrm[0] += u[1] * w[2] - u[2] * w[1]; nrm[1] += u[2] * w[0] - u[0] * w[2]; nrm[2] += u[0] * w[1] - u[1] * w[0];
    }
    std::vector<Point_3> nb;
    nb.reserve(neighbors);
    Search search(tree, pts[i], static_cast<unsigned int>(neighbors), 0, true, dist);
    for(const auto& it : search) nb.push_back(pts[it.first]);
    if(nb.size() >= (jet_degree + 1) * (jet_degree + 2) / 2)
    {
      try
      {
        Monge fitter;
        typename Monge::Monge_form mf = fitter(nb.begin(), nb.end(), jet_degree, 2);
        const double nl = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
        if(nl > 0.) mf.comply_wrt_given_normal(typename Kernel::Vector_3(nrm[0] / nl, nrm[1] / nl, nrm[2] / nl));
        pc.k_max = CGAL::to_double(mf.principal_curvatures(0));
        pc.k_min = CGAL::to_double(mf.principal_curvatures(1));
        const auto d1 = mf.maximal_principal_direction(), d2 = mf.minimal_principal_direction(), nn = mf.normal_direction();
        pc.d_max = { CGAL::to_double(d1.x()), CGAL::to_double(d1.y()), CGAL::to_double(d1.z()) };
        pc.d_min = { CGAL::to_double(d2.x()), CGAL::to_double(d2.y()), CGAL::to_double(d2.z()) };
        pc.normal = { CGAL::to_double(nn.x()), CGAL::to_double(nn.y()), CGAL::to_double(nn.z()) };
        pc.valid = std::isfinite(pc.k_max) && std::isfinite(pc.k_min);
        if(pc.k_max < pc.k_min) { std::swap(pc.k_max, pc.k_min); std::swap(pc.d_max, pc.d_min); }
      }
      catch(...) { pc.valid = false; }
    }
    out[j] = pc;
    return true;
  });
}

// The face attributes of compute_curvature_attributes() from the curvatures known at some
// vertices (`curv(v)` returns a pointer, null where unknown).
template <typename PolygonMesh, typename CurvatureOf, typename ImportanceMap, typename AlignmentMap>
void face_attributes(const PolygonMesh& pmesh, const CurvatureOf& curv, const std::vector<double>& mags_in,
                     ImportanceMap importance, AlignmentMap alignment)
{
  std::vector<double> mags = mags_in;
  double lo = 0., hi = 0.;
  if(!mags.empty())
  {
    std::sort(mags.begin(), mags.end());
    lo = mags.front();
    hi = mags[std::min(mags.size() - 1, static_cast<std::size_t>(0.95 * double(mags.size())))];
  }
  for(auto f : faces(pmesh))
  {
    double m = 0.;
    std::size_t k = 0;
    Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
    Eigen::Vector3d N = Eigen::Vector3d::Zero();
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh))
    {
      const Principal_curvatures* pc = curv(target(h, pmesh));
      if(!pc || !pc->valid) continue;
      m += std::fabs(pc->k_max) + std::fabs(pc->k_min);
      const Eigen::Vector3d d(pc->d_max[0], pc->d_max[1], pc->d_max[2]);
      T += d * d.transpose();
      N += Eigen::Vector3d(pc->normal[0], pc->normal[1], pc->normal[2]);
      ++k;
    }
    if(k == 0) { put(importance, f, 1.); put(alignment, f, std::array<double, 3>{ { 0., 0., 0. } }); continue; }
    m /= double(k);
    const double t = (hi > lo) ? (std::min)(1., (std::max)(0., (m - lo) / (hi - lo))) : 0.;
    put(importance, f, 1. + 2. * t);
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(T);
    Eigen::Vector3d d = es.eigenvectors().col(2);
    if(N.norm() > 0.) { N.normalize(); d -= d.dot(N) * N; }
    if(d.norm() > 0.) d.normalize();
    put(alignment, f, std::array<double, 3>{ { d[0], d[1], d[2] } });
  }
}

} // namespace Curvature
} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * estimates the principal curvatures of `pmesh` at every vertex with
 * `CGAL::Monge_via_jet_fitting` (Monge degree 2, jet degree 4 when `neighbors >= 15`,
 * 2 otherwise) on the
 * `neighbors` nearest vertices (kd-tree `Orthogonal_k_neighbor_search`, built once),
 * and writes them to `curvatures`, a writable property map from vertices to
 * `Principal_curvatures`. The normal is oriented by the vertex's incident
 * faces (sum of the corner cross products), and the directions follow it.
 * The vertices are processed in parallel when \cgal is linked with TBB
 * (`CGAL::Parallel_if_available_tag`); the result does not depend on it.
 *
 * \tparam PolygonMesh a model of `FaceGraph`
 * \param neighbors number of neighbours of the fitting, at least 6 (default 24)
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`} \cgalParamNEnd
 *   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
 * \cgalNamedParamsEnd
 * \throws Bad_input_error if the mesh has fewer than `neighbors` vertices or `neighbors < 6`.
 */
template <typename PolygonMesh, typename CurvatureMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
void estimate_principal_curvatures(const PolygonMesh& pmesh, CurvatureMap curvatures, std::size_t neighbors = 24,
                                   const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<PolygonMesh, CGAL_NP_CLASS>::type Kernel;
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;

  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, pmesh));

  std::vector<vertex_descriptor> vs(vertices(pmesh).begin(), vertices(pmesh).end());
  if(neighbors < 6) throw Bad_input_error(Bad_input_error::OTHER, "estimate_principal_curvatures: needs at least 6 neighbours");
  if(vs.size() < neighbors)
    throw Bad_input_error(Bad_input_error::EMPTY, "estimate_principal_curvatures: fewer vertices than neighbours");
  // a degree-4 jet (15 coefficients) removes the O(h^2) bias of a degree-2 fit on curved
  // patches (5 % on a sphere sampled with 24 neighbours); it needs 15 points
  const std::size_t jet_degree = neighbors >= 15 ? 4 : 2;
  std::vector<Principal_curvatures> out;
  internal::Curvature::estimate<PolygonMesh, decltype(vpm), Kernel>(pmesh, vpm, vs, std::vector<std::size_t>(), neighbors,
                                                                     jet_degree, out);
  for(std::size_t i = 0; i < vs.size(); ++i) put(curvatures, vs[i], out[i]);
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * computes the default attributes of qCoarsen (seed section 4.3.2) per face:
 * an importance scalar from the curvature magnitude `|k_max| + |k_min|`
 * averaged over the corners, mapped linearly to `[1, 3]` (1 for the flattest
 * face, 3 for the most curved, after clamping the magnitudes at their 95th
 * percentile so that a few spikes do not flatten the map), and an alignment
 * vector: the maximal principal direction, averaged over the corners as an
 * orientation tensor (directions are defined up to sign) and projected onto
 * the face's tangent plane. Faces whose corners all failed the fitting get
 * importance 1 and a null vector.
 *
 * \param importance writable property map from faces to `double`
 * \param alignment writable property map from faces to `std::array<double, 3>`
 */
template <typename PolygonMesh, typename ImportanceMap, typename AlignmentMap, typename CGAL_NP_TEMPLATE_PARAMETERS>
void compute_curvature_attributes(const PolygonMesh& pmesh, ImportanceMap importance, AlignmentMap alignment,
                                  std::size_t neighbors = 24, const CGAL_NP_CLASS& np = parameters::default_values())
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  auto curv = get(CGAL::dynamic_vertex_property_t<Principal_curvatures>(), pmesh);
  estimate_principal_curvatures(pmesh, curv, neighbors, np);
  std::vector<double> mags;
  for(auto v : vertices(pmesh))
  {
    const Principal_curvatures pc = get(curv, v);
    if(pc.valid) mags.push_back(std::fabs(pc.k_max) + std::fabs(pc.k_min));
  }
  // get() of a dynamic map returns by value: keep the copy alive while it is used
  Principal_curvatures tmp;
  internal::Curvature::face_attributes(
      pmesh, [&](vertex_descriptor v) -> const Principal_curvatures* { tmp = get(curv, v); return &tmp; }, mags,
      importance, alignment);
}

namespace internal {
namespace Curvature {

// The attributes of compute_curvature_attributes(), fast variant used by qcoarsen(): the
// curvatures are estimated only at a set of vertices that touches every face (chosen greedily
// in the order of faces(pmesh): for a face without an estimated corner, its corner that touches
// the most such faces; every original vertex of a linear quad split, a sixth of its vertices,
// and about a quarter of the vertices of a regular quad mesh), with a degree-2 jet on `neighbors`
// neighbours (the kd-tree holds all the vertices); each face averages its estimated corners.
template <typename PolygonMesh, typename ImportanceMap, typename AlignmentMap, typename VPM, typename Kernel>
void fast_face_attributes(const PolygonMesh& pmesh, ImportanceMap importance, AlignmentMap alignment,
                          std::size_t neighbors, const VPM& vpm, const Kernel&)
{
  typedef typename boost::graph_traits<PolygonMesh>::vertex_descriptor vertex_descriptor;
  std::vector<vertex_descriptor> vs(vertices(pmesh).begin(), vertices(pmesh).end());
  if(neighbors < 6) throw Bad_input_error(Bad_input_error::OTHER, "curvature attributes: needs at least 6 neighbours");
  if(vs.size() < neighbors) throw Bad_input_error(Bad_input_error::EMPTY, "curvature attributes: fewer vertices than neighbours");
  auto index = get(CGAL::dynamic_vertex_property_t<std::size_t>(), pmesh);
  for(std::size_t i = 0; i < vs.size(); ++i) put(index, vs[i], i);
  const std::size_t none = std::size_t(-1);
  std::vector<std::size_t> slot(vs.size(), none), at;
  typedef typename boost::graph_traits<PolygonMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  // whether a face has an estimated corner
  auto covered = get(CGAL::dynamic_face_property_t<bool>(), pmesh);
  for(face_descriptor f : faces(pmesh)) put(covered, f, false);
  for(face_descriptor f : faces(pmesh))
  {
    if(get(covered, f)) continue;
    // the corner that touches the most faces without an estimated corner (the first of them
    // from halfedge(f) on a tie)
    halfedge_descriptor best = halfedge(f, pmesh);
    std::size_t best_count = 0;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh))
    {
      std::size_t count = 0;
      for(face_descriptor g : CGAL::faces_around_target(h, pmesh))
        if(g != boost::graph_traits<PolygonMesh>::null_face() && !get(covered, g)) ++count;
      if(count > best_count)
      {
        best = h;
        best_count = count;
      }
    }
    const std::size_t i = get(index, target(best, pmesh));
    slot[i] = at.size();
    at.push_back(i);
    for(face_descriptor g : CGAL::faces_around_target(best, pmesh))
      if(g != boost::graph_traits<PolygonMesh>::null_face()) put(covered, g, true);
  }
  std::vector<Principal_curvatures> out;
  estimate<PolygonMesh, VPM, Kernel>(pmesh, vpm, vs, at, neighbors, 2, out);
  std::vector<double> mags;
  for(const Principal_curvatures& pc : out)
    if(pc.valid) mags.push_back(std::fabs(pc.k_max) + std::fabs(pc.k_min));
  face_attributes(
      pmesh,
      [&](vertex_descriptor v) -> const Principal_curvatures* {
        const std::size_t k = slot[get(index, v)];
        return k == none ? nullptr : &out[k];
      },
      mags, importance, alignment);
}

} // namespace Curvature
} // namespace internal

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_CURVATURE_ATTRIBUTES_H
