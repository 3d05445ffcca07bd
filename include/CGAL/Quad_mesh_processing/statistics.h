// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_STATISTICS_H
#define CGAL_QUAD_MESH_PROCESSING_STATISTICS_H

#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/polychords.h>
#include <CGAL/Quad_mesh_processing/internal/json.h>
#include <CGAL/Quad_mesh_processing/internal/mesh_indices.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Quad_mesh_processing {

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * The measurements of a polygon mesh that every part of the package (tests,
 * `qmp stats`, benchmarks) reports, defined once (see the user manual,
 * section "Measurements"). Computed by `compute_statistics()`.
 */
struct Quad_mesh_statistics
{
  /// Valence (number of incident edges) statistics.
  struct Valence
  {
    std::size_t interior_vertices = 0;       ///< non-isolated vertices not on the boundary
    double percent_ideal = 100.;             ///< share (0-100) of interior vertices of valence 4; 100 if there is none
    std::size_t extraordinary = 0;           ///< interior vertices of valence != 4
    std::size_t worst = 4;                   ///< interior valence farthest from 4, ties to the larger; 4 if there is none
    std::size_t boundary_vertices = 0;       ///< vertices on the boundary
    std::size_t boundary_extraordinary = 0;  ///< boundary vertices of valence != 3
    std::size_t boundary_worst = 3;          ///< boundary valence farthest from 3, ties to the larger; 3 if there is none
  };
  /// Scaled Jacobian statistics over the quadrilateral faces.
  struct Scaled_jacobian
  {
    std::size_t count = 0;           ///< number of quads measured
    double min = 0., median = 0., mean = 0.;
    double inverted_fraction = 0.;   ///< share of quads with SJ < 0
  };
  /// Corner angle statistics (degrees) over all faces.
  struct Angles
  {
    std::size_t count = 0;           ///< number of corners measured (corners with a zero-length edge are skipped)
    double mean = 0., stddev = 0.;   ///< mean and population standard deviation
  };
  /// Polychord statistics (only when the mesh is quad-only).
  struct Polychords
  {
    std::size_t count = 0, open = 0, closed = 0, self_intersecting = 0, self_adjacent = 0;
  };

  std::size_t vertices = 0, edges = 0, faces = 0;
  bool quad_only = false;
  std::size_t boundary_loops = 0;
  long euler_characteristic = 0;
  bool manifold = true;
  std::size_t connected_components = 0;
  std::size_t quads_without_four_unique_chords = 0;
  Valence valence;
  Scaled_jacobian scaled_jacobian;
  Angles angles;
  bool has_polychords = false;       ///< `false` when the mesh is not quad-only
  Polychords polychords;
};

namespace internal {

// The four corner terms sj_i of scaled_jacobian() (all 0 for a zero normal).
template <typename Point_3>
std::array<double, 4> corner_scaled_jacobians(const std::array<Point_3, 4>& p)
{
  auto sub = [](const Point_3& a, const Point_3& b) {
    return std::array<double, 3>{ CGAL::to_double(a.x()) - CGAL::to_double(b.x()),
                                  CGAL::to_double(a.y()) - CGAL::to_double(b.y()),
                                  CGAL::to_double(a.z()) - CGAL::to_double(b.z()) };
  };
  auto cross = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::array<double, 3>{ a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  std::array<double, 4> sj{ { 0., 0., 0., 0. } };
  std::array<double, 3> n = cross(sub(p[2], p[0]), sub(p[3], p[1]));
  const double nl = std::sqrt(dot(n, n));
  if(!(nl > 0.)) return sj;
  for(double& c : n) c /= nl;
  // the edges e_i = p(i+1) - p(i) and their lengths, once each: at corner i, e1 = e_i and
  // e2 = p(i-1) - p(i) = -e_(i-1) (a negation is exact, so |e2| is bitwise |e_(i-1)|)
  std::array<std::array<double, 3>, 4> e;
  std::array<double, 4> len;
  for(int i = 0; i < 4; ++i)
  {
    e[std::size_t(i)] = sub(p[std::size_t((i + 1) % 4)], p[std::size_t(i)]);
    len[std::size_t(i)] = std::sqrt(dot(e[std::size_t(i)], e[std::size_t(i)]));
  }
  for(int i = 0; i < 4; ++i)
  {
    const std::array<double, 3>& e1 = e[std::size_t(i)];
    const std::array<double, 3>& ep = e[std::size_t((i + 3) % 4)];
    const std::array<double, 3> e2{ { -ep[0], -ep[1], -ep[2] } };
    const double l = len[std::size_t(i)] * len[std::size_t((i + 3) % 4)];
    sj[std::size_t(i)] = (l > 0.) ? dot(n, cross(e1, e2)) / l : 0.;
  }
  return sj;
}

} // namespace internal

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * returns the scaled Jacobian of the quad with corners `p[0..3]` in face order:
 * `n = unit(cross(p2 - p0, p3 - p1))`; at corner `i`, `e1 = p(i+1) - p(i)`,
 * `e2 = p(i-1) - p(i)`, `sj_i = dot(n, cross(e1, e2)) / (|e1| |e2|)`; the
 * result is `min_i sj_i`. A zero-length edge or a zero normal gives 0.
 */
template <typename Point_3>
double scaled_jacobian(const std::array<Point_3, 4>& p)
{
  const std::array<double, 4> c = internal::corner_scaled_jacobians(p);
  double sj = 1.;
  for(double x : c) sj = (std::min)(sj, x);
  return sj;
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * writes the scaled Jacobian of every quad face of `pmesh` to `out`, in the
 * order of `faces(pmesh)` (non-quad faces are skipped).
 */
template <typename PolygonMesh, typename OutputIterator, typename CGAL_NP_TEMPLATE_PARAMETERS>
OutputIterator scaled_jacobians(const PolygonMesh& pmesh, OutputIterator out,
                                const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, pmesh));
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
  for(auto f : faces(pmesh))
  {
    std::array<Point, 4> q;
    int k = 0;
    bool quad = true;
    // corners in face order, starting at source(halfedge(f))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh))
    {
      if(k == 4) { quad = false; break; }
      q[k++] = get(vpm, source(h, pmesh));
    }
    if(!quad || k != 4) continue;
    *out++ = scaled_jacobian(q);
  }
  return out;
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * computes the statistics of `pmesh` (see `Quad_mesh_statistics`) in time
 * `O(n log n)` (the median needs a sort). Any polygon mesh is accepted:
 * quantities that need quads are computed on the quads only (scaled
 * Jacobian) or skipped (polychords) when the mesh is not quad-only.
 *
 * \tparam PolygonMesh a model of `FaceGraph`
 * \cgalNamedParamsBegin
 *   \cgalParamNBegin{vertex_point_map}
 *     \cgalParamDescription{a property map associating points to the vertices of `pmesh`}
 *     \cgalParamDefault{`boost::get(CGAL::vertex_point, pmesh)`}
 *   \cgalParamNEnd
 * \cgalNamedParamsEnd
 * \throws Bad_input_error if `pmesh` has a non-finite coordinate or an invalid halfedge structure.
 */
template <typename PolygonMesh, typename CGAL_NP_TEMPLATE_PARAMETERS>
Quad_mesh_statistics compute_statistics(const PolygonMesh& pmesh,
                                        const CGAL_NP_CLASS& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  auto vpm = choose_parameter(get_parameter(np, internal_np::vertex_point),
                              get_const_property_map(CGAL::vertex_point, pmesh));

  const Mesh_validity mv = check_mesh_validity(pmesh, np);
  if(!mv.combinatorially_valid)
    throw Bad_input_error(Bad_input_error::INVALID, "statistics: the halfedge structure is invalid");
  if(!mv.is_finite())
    throw Bad_input_error(Bad_input_error::NON_FINITE, "statistics: " + mv.first_problem());

  Quad_mesh_statistics s;
  s.vertices = mv.number_of_vertices;
  s.edges = mv.number_of_edges;
  s.faces = mv.number_of_faces;
  s.quad_only = mv.is_quad_only();
  s.boundary_loops = mv.boundary_loops;
  s.euler_characteristic = mv.euler_characteristic;
  s.manifold = mv.is_manifold();
  s.connected_components = mv.connected_components;
  s.quads_without_four_unique_chords = mv.quads_without_four_unique_chords;

  // valences
  auto farther = [](std::size_t a, std::size_t b, long ideal) { // is a worse than b?
    const long da = std::labs(static_cast<long>(a) - ideal), db = std::labs(static_cast<long>(b) - ideal);
    return da > db || (da == db && a > b);
  };
  std::size_t ideal = 0;
  for(auto v : vertices(pmesh))
  {
    const std::size_t val = internal::vertex_valence(v, pmesh);
    if(val == 0) continue;
    if(internal::is_boundary_vertex(v, pmesh))
    {
      ++s.valence.boundary_vertices;
      if(val != 3) ++s.valence.boundary_extraordinary;
      if(farther(val, s.valence.boundary_worst, 3)) s.valence.boundary_worst = val;
    }
    else
    {
      ++s.valence.interior_vertices;
      if(val == 4) ++ideal; else ++s.valence.extraordinary;
      if(farther(val, s.valence.worst, 4)) s.valence.worst = val;
    }
  }
  if(s.valence.interior_vertices > 0)
    s.valence.percent_ideal = 100. * double(ideal) / double(s.valence.interior_vertices);

  // scaled Jacobian
  std::vector<double> sj;
  scaled_jacobians(pmesh, std::back_inserter(sj), np);
  s.scaled_jacobian.count = sj.size();
  if(!sj.empty())
  {
    double sum = 0.;
    std::size_t inverted = 0;
    for(double x : sj) { sum += x; if(x < 0.) ++inverted; }
    std::sort(sj.begin(), sj.end());
    s.scaled_jacobian.min = sj.front();
    s.scaled_jacobian.median = sj[(sj.size() - 1) / 2];
    s.scaled_jacobian.mean = sum / double(sj.size());
    s.scaled_jacobian.inverted_fraction = double(inverted) / double(sj.size());
  }

  // angles: every corner of every face
  double asum = 0., asum2 = 0.;
  std::vector<double> angles;
  for(auto f : faces(pmesh))
  {
    for(auto h : CGAL::halfedges_around_face(halfedge(f, pmesh), pmesh))
    {
      const auto& p = get(vpm, target(h, pmesh));
      const auto& a = get(vpm, source(h, pmesh));
      const auto& b = get(vpm, target(next(h, pmesh), pmesh));
      const double e1[3] = { CGAL::to_double(b.x()) - CGAL::to_double(p.x()), CGAL::to_double(b.y()) - CGAL::to_double(p.y()),
                             CGAL::to_double(b.z()) - CGAL::to_double(p.z()) };
      const double e2[3] = { CGAL::to_double(a.x()) - CGAL::to_double(p.x()), CGAL::to_double(a.y()) - CGAL::to_double(p.y()),
                             CGAL::to_double(a.z()) - CGAL::to_double(p.z()) };
      const double l = std::sqrt(e1[0] * e1[0] + e1[1] * e1[1] + e1[2] * e1[2]) *
                       std::sqrt(e2[0] * e2[0] + e2[1] * e2[1] + e2[2] * e2[2]);
      if(!(l > 0.)) continue;
      double c = (e1[0] * e2[0] + e1[1] * e2[1] + e1[2] * e2[2]) / l;
      c = (std::max)(-1., (std::min)(1., c));
      const double deg = std::acos(c) * 180. / CGAL_PI;
      angles.push_back(deg);
      asum += deg;
    }
  }
  s.angles.count = angles.size();
  if(!angles.empty())
  {
    s.angles.mean = asum / double(angles.size());
    for(double a : angles) asum2 += (a - s.angles.mean) * (a - s.angles.mean);
    s.angles.stddev = std::sqrt(asum2 / double(angles.size()));
  }

  // polychords
  if(s.quad_only)
  {
    s.has_polychords = true;
    std::vector<Polychord<PolygonMesh>> pcs;
    polychords(pmesh, std::back_inserter(pcs));
    s.polychords.count = pcs.size();
    for(const auto& p : pcs)
    {
      if(p.is_closed) ++s.polychords.closed; else ++s.polychords.open;
      if(p.is_self_intersecting) ++s.polychords.self_intersecting;
      if(p.is_self_adjacent) ++s.polychords.self_adjacent;
    }
  }
  return s;
}

/*!
 * \ingroup PkgQuadMeshProcessingRef
 *
 * writes `s` as a JSON object, with the key names of the user manual
 * (`valence.percent_ideal`, `scaled_jacobian.min`, ... as nested objects).
 * `polychords` is `null` when the mesh is not quad-only, `scaled_jacobian`
 * is `null` when there is no quad.
 */
inline void write_json(std::ostream& os, const Quad_mesh_statistics& s, const std::string& indent = "")
{
  using internal::json_number;
  const std::string i1 = indent + "  ", i2 = indent + "    ";
  os << "{\n"
     << i1 << "\"vertices\": " << s.vertices << ",\n"
     << i1 << "\"edges\": " << s.edges << ",\n"
     << i1 << "\"faces\": " << s.faces << ",\n"
     << i1 << "\"quad_only\": " << (s.quad_only ? "true" : "false") << ",\n"
     << i1 << "\"boundary_loops\": " << s.boundary_loops << ",\n"
     << i1 << "\"euler_characteristic\": " << s.euler_characteristic << ",\n"
     << i1 << "\"manifold\": " << (s.manifold ? "true" : "false") << ",\n"
     << i1 << "\"connected_components\": " << s.connected_components << ",\n"
     << i1 << "\"quads_without_four_unique_chords\": " << s.quads_without_four_unique_chords << ",\n"
     << i1 << "\"valence\": {\n"
     << i2 << "\"interior_vertices\": " << s.valence.interior_vertices << ",\n"
     << i2 << "\"percent_ideal\": " << json_number(s.valence.percent_ideal) << ",\n"
     << i2 << "\"extraordinary\": " << s.valence.extraordinary << ",\n"
     << i2 << "\"worst\": " << s.valence.worst << ",\n"
     << i2 << "\"boundary_vertices\": " << s.valence.boundary_vertices << ",\n"
     << i2 << "\"boundary_extraordinary\": " << s.valence.boundary_extraordinary << ",\n"
     << i2 << "\"boundary_worst\": " << s.valence.boundary_worst << "\n"
     << i1 << "},\n";
  os << i1 << "\"scaled_jacobian\": ";
  if(s.scaled_jacobian.count == 0) os << "null,\n";
  else
    os << "{\n"
       << i2 << "\"count\": " << s.scaled_jacobian.count << ",\n"
       << i2 << "\"min\": " << json_number(s.scaled_jacobian.min) << ",\n"
       << i2 << "\"median\": " << json_number(s.scaled_jacobian.median) << ",\n"
       << i2 << "\"mean\": " << json_number(s.scaled_jacobian.mean) << ",\n"
       << i2 << "\"inverted_fraction\": " << json_number(s.scaled_jacobian.inverted_fraction) << "\n"
       << i1 << "},\n";
  os << i1 << "\"angles\": {\n"
     << i2 << "\"count\": " << s.angles.count << ",\n"
     << i2 << "\"mean\": " << json_number(s.angles.mean) << ",\n"
     << i2 << "\"stddev\": " << json_number(s.angles.stddev) << "\n"
     << i1 << "},\n";
  os << i1 << "\"polychords\": ";
  if(!s.has_polychords) os << "null\n";
  else
    os << "{\n"
       << i2 << "\"count\": " << s.polychords.count << ",\n"
       << i2 << "\"open\": " << s.polychords.open << ",\n"
       << i2 << "\"closed\": " << s.polychords.closed << ",\n"
       << i2 << "\"self_intersecting\": " << s.polychords.self_intersecting << ",\n"
       << i2 << "\"self_adjacent\": " << s.polychords.self_adjacent << "\n"
       << i1 << "}\n";
  os << indent << "}";
}

} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_STATISTICS_H
