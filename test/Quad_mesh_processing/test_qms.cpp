// SPDX-License-Identifier: GPL-3.0-or-later
//
// QMS (simplify_quad_mesh): exact results on generated meshes, feature
// preservation, validity after every run, determinism and cancellation.

#include "test_error_bound.h"
#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/Reference_surface.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/simplify_quad_mesh.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <limits>
#include <unordered_map>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

template <class Mesh>
void expect_valid(const Mesh& m, long euler, std::size_t loops, const std::string& what)
{
  const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
  QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
  QMP_EXPECT_EQ(v.euler_characteristic, euler, what);
  QMP_EXPECT_EQ(v.boundary_loops, loops, what);
  QMP_EXPECT_EQ(v.connected_components, std::size_t(1), what);
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
  QMP_EXPECT(s.scaled_jacobian.min > 0., what << ": inverted or degenerate quad, SJ min " << s.scaled_jacobian.min);
}

struct Counting_visitor : QMP::Quad_simplification_visitor_base
{
  std::size_t* calls;
  std::size_t* last;
  bool* monotone;
  std::size_t cancel_after;
  Counting_visitor(std::size_t* c, std::size_t* l, bool* m, std::size_t cancel = 0) : calls(c), last(l), monotone(m), cancel_after(cancel) {}
  void on_started(std::size_t f) { *last = f; }
  bool on_progress(std::size_t f, std::size_t)
  {
    if(f >= *last) *monotone = false;
    *last = f;
    ++*calls;
    return cancel_after == 0 || *calls < cancel_after;
  }
};

template <class Mesh>
void test_cube()
{
  const std::string what = std::string("QMS cube 4x4 -> 6, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_cube(4, m);
  std::size_t calls = 0, last = 0;
  bool monotone = true;
  const auto r = QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(std::size_t(6)).visitor(Counting_visitor(&calls, &last, &monotone)));
  QMP_EXPECT_EQ(count_faces(m), std::size_t(6), what);
  QMP_EXPECT_EQ(r.final_faces, std::size_t(6), what);
  QMP_EXPECT_EQ(r.diagonal_collapses, std::size_t(0), what << ": a cube needs polychord collapses only");
  QMP_EXPECT_EQ(r.polychord_collapses, std::size_t(9), what << ": 3 x (4 - 1) polychords");
  QMP_EXPECT(monotone && calls == r.polychord_collapses, what << ": the face count decreases at every step");
  expect_valid(m, 2, 0, what);
  const auto s = QMP::compute_statistics(m);
  QMP_EXPECT_EQ(s.valence.extraordinary, std::size_t(8), what);
  QMP_EXPECT_EQ(s.vertices, std::size_t(8), what);
}

template <class Mesh>
void test_torus()
{
  const std::string what = std::string("QMS torus 12x9 -> 3x3, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_torus(12, 9, m);
  const auto r = QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(std::size_t(9)));
  QMP_EXPECT_EQ(count_faces(m), std::size_t(9), what);
  QMP_EXPECT_EQ(r.polychord_collapses, std::size_t(15), what << ": 9 + 6 polychords");
  QMP_EXPECT_EQ(r.edge_rotations, std::size_t(0), what << ": no rotation improves a regular mesh");
  expect_valid(m, 0, 0, what);
  const auto s = QMP::compute_statistics(m);
  QMP_EXPECT_NEAR(s.valence.percent_ideal, 100., 0., what);
  // without a target the torus stops at 3 x 3: a 2 x k torus would not have four unique chords
  Mesh t;
  QMP::make_quad_torus(6, 5, t);
  QMP::simplify_quad_mesh(t);
  QMP_EXPECT_EQ(count_faces(t), std::size_t(9), what << ": as far as possible");
  expect_valid(t, 0, 0, what);
}

template <class Mesh>
void test_grid_and_genus2()
{
  const std::string name = mesh_name<Mesh>();
  {
    Mesh m;
    QMP::make_quad_grid(8, 6, m);
    QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(std::size_t(4)));
    QMP_EXPECT_EQ(count_faces(m), std::size_t(4), "grid 8x6 -> 2x2, " << name);
    expect_valid(m, 1, 1, "grid, " + name);
  }
  {
    Mesh m;
    QMP::make_quad_genus2(3, m);
    const std::size_t f0 = count_faces(m);
    const auto r = QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(f0 / 4));
    QMP_EXPECT(count_faces(m) >= f0 / 4 && count_faces(m) <= f0 / 4 + 30, "genus 2: " << count_faces(m) << " faces for target " << f0 / 4 << ", " << name);
    expect_valid(m, -2, 0, "genus 2, " + name);
    std::cout << "genus 2 (" << name << "): " << f0 << " -> " << count_faces(m) << " faces, " << r.polychord_collapses
              << " polychord collapses, " << r.diagonal_collapses << " diagonal collapses" << std::endl;
  }
}

template <class Mesh>
void test_irregular()
{
  const std::string what = std::string("QMS split icosahedron, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_split_icosahedron(3, m); // 960 quads
  const auto before = QMP::compute_statistics(m);
  const auto r = QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(std::size_t(240)));
  const auto after = QMP::compute_statistics(m);
  QMP_EXPECT(count_faces(m) >= 240 && count_faces(m) <= 260, what << ": " << count_faces(m) << " faces");
  expect_valid(m, 2, 0, what);
  std::cout << what << ": " << before.faces << " -> " << after.faces << " faces, ideal " << before.valence.percent_ideal
            << "% -> " << after.valence.percent_ideal << "%, SJ min " << after.scaled_jacobian.min << ", "
            << r.polychord_collapses << " polychord + " << r.diagonal_collapses << " diagonal collapses" << std::endl;
}

// The largest distance of a quad centroid of `m` to `input`, relative to the input's bounding-box
// diagonal (the measure of the rotations' error guard).
template <class Mesh>
double worst_centroid_distance(const Mesh& input, const Mesh& m)
{
  const QMP::Reference_surface<Kernel> reference(input);
  double worst = 0.;
  for(auto f : faces(m))
  {
    double c[3] = { 0., 0., 0. };
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
      for(int i = 0; i < 3; ++i) c[i] += 0.25 * get(CGAL::vertex_point, m, v)[i];
    worst = (std::max)(worst, reference.squared_distance(Point_3(c[0], c[1], c[2])));
  }
  return std::sqrt(worst) / reference.bbox_diagonal();
}

// The rotations after the collapses (edge_rotations, default true): the same collapses, then
// rotations that only cancel extraordinary vertices, within the error guard's floor (0.01 d_B,
// or the worst quad centroid after the collapses if farther).
template <class Mesh>
void test_rotations()
{
  const std::string what = std::string("QMS rotations, split triangulated torus 576 -> 144, ") + mesh_name<Mesh>();
  Mesh input, off, on;
  QMP::make_quad_torus(12, 8, input);
  CGAL::Polygon_mesh_processing::triangulate_faces(input);
  QMP::linear_quad_split(input);
  CGAL::copy_face_graph(input, off);
  CGAL::copy_face_graph(input, on);
  const auto r_off = QMP::simplify_quad_mesh(off, QMP::parameters::edge_rotations(false, QMP::parameters::target_face_count(std::size_t(144))));
  const auto r_on = QMP::simplify_quad_mesh(on, QMP::parameters::target_face_count(std::size_t(144)));
  QMP_EXPECT_EQ(r_off.edge_rotations, std::size_t(0), what);
  QMP_EXPECT(r_on.edge_rotations > 0, what << ": no rotation applied");
  QMP_EXPECT_EQ(r_on.polychord_collapses, r_off.polychord_collapses, what << ": the collapses come first");
  QMP_EXPECT_EQ(r_on.diagonal_collapses, r_off.diagonal_collapses, what << ": the collapses come first");
  QMP_EXPECT_EQ(count_faces(on), count_faces(off), what << ": rotations keep the face count");
  expect_valid(on, 0, 0, what);
  const auto s_off = QMP::compute_statistics(off), s_on = QMP::compute_statistics(on);
  QMP_EXPECT(s_on.valence.extraordinary < s_off.valence.extraordinary,
             what << ": " << s_off.valence.extraordinary << " -> " << s_on.valence.extraordinary << " extraordinary vertices");
  // each rotation keeps the centroids of its two new quads within the floor of the input or no
  // farther than before (the quads around a moved end are not checked: without the smoothing,
  // the worst centroid of the Surface_mesh torus goes from 0.043 to 0.061 d_B), and the
  // smoothing moves the vertices back onto the input; the error may grow by up to the floor
  // (measured on the mesh after the same collapses, without rotations and smoothing)
  Mesh collapsed;
  CGAL::copy_face_graph(input, collapsed);
  QMP::simplify_quad_mesh(collapsed, QMP::parameters::edge_rotations(false, QMP::parameters::target_face_count(std::size_t(144)).number_of_iterations(0)));
  const double floor = (std::max)(0.01, worst_centroid_distance(input, collapsed));
  const double h_off = QMP::hausdorff_error(input, off).relative, h_on = QMP::hausdorff_error(input, on).relative;
  QMP_EXPECT(h_on <= h_off + floor, what << ": Hausdorff " << h_off << " -> " << h_on << " d_B, floor " << floor);
  std::cout << what << ": " << r_on.edge_rotations << " rotations, extraordinary vertices " << s_off.valence.extraordinary
            << " -> " << s_on.valence.extraordinary << ", Hausdorff " << h_off << " -> " << h_on << " d_B, SJ min "
            << s_off.scaled_jacobian.min << " -> " << s_on.scaled_jacobian.min << ", floor " << floor << " d_B" << std::endl;
}

// The third run of rotations, on the shaped mesh (after the smoothing and the shape passes):
// on the split triangulated 24 x 16 torus to a quarter, QMS left 52 extraordinary vertices
// without it (measured on Surface_mesh at commit a45d99e~1) and 48 with it; 38 (Surface_mesh)
// and 39 (Polyhedron_3) since the floor of the rotations' guard is the worst quad centroid after
// the collapses (0.01 d_B before).
template <class Mesh>
void test_shaped_rotations()
{
  const std::string what = std::string("QMS rotations on the shaped mesh, split triangulated torus 2304 -> 576, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_torus(24, 16, m);
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  QMP::linear_quad_split(m);
  const auto r = QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(std::size_t(576)));
  QMP_EXPECT_EQ(count_faces(m), std::size_t(576), what);
  expect_valid(m, 0, 0, what);
  const auto s = QMP::compute_statistics(m);
  QMP_EXPECT(s.valence.extraordinary <= std::size_t(44), what << ": " << s.valence.extraordinary << " extraordinary vertices");
  std::cout << what << ": " << r.edge_rotations << " rotations, " << s.valence.extraordinary << " extraordinary vertices, SJ min "
            << s.scaled_jacobian.min << std::endl;
}

template <class Mesh>
void test_features()
{
  const std::string what = std::string("QMS cube with feature edges, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_cube(6, m, 6.);
  std::unordered_map<typename boost::graph_traits<Mesh>::edge_descriptor, bool> fm;
  auto vpm = get(CGAL::vertex_point, m);
  auto on_edge = [](const Point_3& p) {
    int k = 0;
    for(int i = 0; i < 3; ++i) k += (p[i] == 0. || p[i] == 6.) ? 1 : 0;
    return k >= 2;
  };
  for(auto e : edges(m)) fm[e] = on_edge(get(vpm, source(e, m))) && on_edge(get(vpm, target(e, m)));
  auto ecm = boost::make_assoc_property_map(fm);
  const auto r = QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(std::size_t(6)).edge_is_constrained_map(ecm));
  expect_valid(m, 2, 0, what);
  // the operators refuse to collapse a crossed feature edge, which blocks every ring of the cube:
  // only quad vertex merges away from the edges remain (123 faces with the default weights)
  QMP_EXPECT(count_faces(m) < 150, what << ": simplified from 216 to " << count_faces(m) << " faces");
  QMP_EXPECT(r.refusals.count(QMP::Operation_status::feature_violation) > 0, what << ": the features did constrain it");
  // feature graph: 8 corners of feature degree 3, every other feature vertex of degree 2, 12 curves
  std::size_t corners = 0, curve = 0, bad = 0, fedges = 0;
  for(auto v : vertices(m))
  {
    std::size_t d = 0;
    for(auto h : CGAL::halfedges_around_target(v, m)) d += fm[edge(h, m)] ? 1 : 0;
    if(d == 3) ++corners; else if(d == 2) ++curve; else if(d != 0) ++bad;
  }
  for(auto e : edges(m)) fedges += fm[e] ? 1 : 0;
  QMP_EXPECT_EQ(corners, std::size_t(8), what);
  QMP_EXPECT_EQ(bad, std::size_t(0), what);
  QMP_EXPECT_EQ(fedges, curve + 12, what << ": 12 curves between the corners");
  // every feature edge still lies on a cube edge
  for(auto e : edges(m))
    if(fm[e]) QMP_EXPECT(on_edge(get(vpm, source(e, m))) && on_edge(get(vpm, target(e, m))), what << ": feature edge off the cube edges");
  std::cout << what << ": " << count_faces(m) << " faces, " << fedges << " feature edges" << std::endl;
}

template <class Mesh>
void test_determinism_and_cancel()
{
  const std::string name = mesh_name<Mesh>();
  Mesh a, b;
  QMP::make_split_icosahedron(2, a);
  QMP::make_split_icosahedron(2, b);
  QMP::simplify_quad_mesh(a, QMP::parameters::target_face_count(std::size_t(80)));
  QMP::simplify_quad_mesh(b, QMP::parameters::target_face_count(std::size_t(80)));
  const Soup sa = to_soup(a), sb = to_soup(b);
  QMP_EXPECT(sa.faces == sb.faces && sa.points == sb.points, "two runs give the same mesh, " << name);

  // The same input at other addresses gives the same mesh (Polyhedron_3 descriptors compare and
  // hash by address; two runs in one process may allocate alike). A triangulated, split cube
  // has ties between merges and polychords through the changed regions; its second copy is
  // built into the memory freed by removing every other face of a third one. Before the fix
  // the two copies gave different meshes on Polyhedron_3.
  {
    auto make = [](Mesh& m) {
      QMP::make_quad_cube(4, m);
      CGAL::Polygon_mesh_processing::triangulate_faces(m);
      QMP::linear_quad_split(m);
    };
    Mesh first, holes, second;
    make(first);
    make(holes);
    const std::vector<typename boost::graph_traits<Mesh>::face_descriptor> fs(faces(holes).begin(), faces(holes).end());
    for(std::size_t i = 0; i < fs.size(); i += 2) CGAL::Euler::remove_face(halfedge(fs[i], holes), holes);
    make(second);
    for(Mesh* m : { &first, &second }) QMP::simplify_quad_mesh(*m, QMP::parameters::target_face_count(count_faces(*m) / 16));
    const Soup s1 = to_soup(first), s2 = to_soup(second);
    QMP_EXPECT(s1.faces == s2.faces && s1.points == s2.points,
               "a copy at other addresses gives the same mesh (" << count_faces(first) << " and " << count_faces(second)
                                                                   << " quads), " << name);
  }

  // The same mesh in other layouts (vertices renumbered, faces reordered, corners rotated, as
  // another file of it) gives the same faces: the spatially sorted copy depends only on the points
  // and the connectivity. The triangulated, split cube has runs of equal coordinates, which the
  // Hilbert sort splits by the order it is given.
  {
    auto make = [](Mesh& m) {
      QMP::make_quad_cube(4, m);
      CGAL::Polygon_mesh_processing::triangulate_faces(m);
      QMP::linear_quad_split(m);
    };
    Mesh base;
    make(base);
    const std::size_t goal = count_faces(base) / 4;
    Mesh first = base;
    QMP::simplify_quad_mesh(first, QMP::parameters::target_face_count(goal));
    const auto reference = canonical_faces(first);
    for(unsigned int seed : { 1u, 2u, 3u })
    {
      Mesh m;
      shuffled_copy(base, seed, m);
      QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(goal));
      QMP_EXPECT(canonical_faces(m) == reference, "layout " << seed << " gives the faces of the first layout ("
                                                            << count_faces(m) << " and " << count_faces(first) << " quads), " << name);
    }
  }

  Mesh c;
  QMP::make_quad_cube(5, c);
  std::size_t calls = 0, last = 0;
  bool monotone = true;
  const auto r = QMP::simplify_quad_mesh(c, QMP::parameters::target_face_count(std::size_t(6)).visitor(Counting_visitor(&calls, &last, &monotone, 3)));
  QMP_EXPECT(r.cancelled && calls == 3, "cancel after 3 deletions, " << name);
  QMP_EXPECT(count_faces(c) > 6, "cancelled before the target, " << name);
  expect_valid(c, 2, 0, "cancelled run, " + name);

  bool thrown = false;
  Mesh tri;
  CGAL::make_icosahedron(tri, Point_3(0, 0, 0), 1.);
  try { QMP::simplify_quad_mesh(tri); } catch(const QMP::Bad_input_error& e) { thrown = e.reason() == QMP::Bad_input_error::NOT_QUAD; }
  QMP_EXPECT(thrown, "a triangle mesh is refused, " << name);
}

// The quality guard (feature_quality_guard): off by default; on, no quad at a feature vertex
// falls below min(0.3, the worst quad of the input) = 0.3 (without smoothing, whose own guard
// keeps the bound too), unless the guard was released.
template <class Mesh>
void test_feature_guard()
{
  const std::string what = std::string("QMS feature quality guard, ") + mesh_name<Mesh>();
  for(int on = 0; on < 2; ++on)
  {
    // the linear split of the triangulated 6 x 6 cube (1,296 quads, worst scaled Jacobian
    // 0.707), its 12 edges marked
    Mesh m;
    QMP::make_quad_cube(6, m, 6.);
    CGAL::Polygon_mesh_processing::triangulate_faces(m);
    QMP::linear_quad_split(m);
    std::unordered_map<typename boost::graph_traits<Mesh>::edge_descriptor, bool> fm;
    auto vpm = get(CGAL::vertex_point, m);
    for(auto e : edges(m))
    {
      const Point_3 p = get(vpm, source(e, m)), q = get(vpm, target(e, m));
      int same = 0; // coordinates extreme and equal at both ends: two on a cube edge
      for(int i = 0; i < 3; ++i) same += (p[i] == q[i] && (p[i] == 0. || p[i] == 6.)) ? 1 : 0;
      fm[e] = same >= 2;
    }
    auto ecm = boost::make_assoc_property_map(fm);
    const auto r = QMP::simplify_quad_mesh(
        m, QMP::parameters::feature_quality_guard(on == 1, QMP::parameters::target_face_count(std::size_t(300))
                                                                 .edge_is_constrained_map(ecm)
                                                                 .number_of_iterations(0u)));
    expect_valid(m, 2, 0, what);
    if(on == 0)
    {
      QMP_EXPECT_EQ(r.quality_refusals, std::size_t(0), what << ": off by default");
      continue;
    }
    QMP_EXPECT(r.quality_refusals > 0, what << ": the guard refused nothing");
    std::cout << what << ": " << count_faces(m) << " faces, " << r.quality_refusals << " refused by the guard"
              << (r.quality_guard_released ? ", released" : "") << std::endl;
    if(r.quality_guard_released) continue;
    std::size_t bad = 0;
    for(auto f : faces(m))
    {
      bool at_feature = false;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m))
        for(auto g : CGAL::halfedges_around_target(target(h, m), m))
          if(fm[edge(g, m)]) at_feature = true;
      if(at_feature && QMP::scaled_jacobian(QMP::internal::Operators::quad_points(f, m, vpm)) < 0.3) ++bad;
    }
    QMP_EXPECT_EQ(bad, std::size_t(0), what << ": quads below 0.3 at a feature vertex");
  }
}

// The error bound (max_relative_error E): a grid with a blade (a row of vertices lifted high)
// simplified to 1/4 loses the blade without the bound; with it, every vertex of the input is
// within E d_B of the result (each quad as the two triangles of PMP::triangulate_faces(), as the
// Hausdorff error is measured) and the 25 samples of every quad (the bound's test points) are
// within E d_B of the input.
template <class Mesh>
void test_error_bound()
{
  const std::string what = std::string("QMS error bound, grid 16x16 with a blade, ") + mesh_name<Mesh>();
  Mesh input;
  qmp_test::make_blade_grid(input);
  const std::size_t target = count_faces(input) / 4;

  Mesh free = input;
  QMP::simplify_quad_mesh(free, QMP::parameters::target_face_count(target));
  const double e_free = QMP::hausdorff_error(input, free, 20000).relative;
  const double E = 0.02;
  QMP_EXPECT(e_free > 2. * E, what << ": without the bound the blade is cut (" << e_free << " d_B)");

  Mesh m = input;
  const auto r = QMP::simplify_quad_mesh(m, QMP::parameters::target_face_count(target, QMP::parameters::max_relative_error(E)));
  expect_valid(m, 1, 1, what);
  QMP_EXPECT(r.error_bound_refusals > 0, what << ": the bound refused nothing");
  QMP_EXPECT(count_faces(m) < count_faces(input), what << ": nothing was simplified");
  const qmp_test::Bound_distances d = qmp_test::bound_distances(input, m);
  const double e_bound = QMP::hausdorff_error(input, m, 20000).relative;
  std::cout << what << ": " << count_faces(m) << " faces (target " << target << "), Hausdorff " << e_free << " d_B without the bound, "
            << e_bound << " with E = " << E << "; farthest input vertex " << d.input_vertex << ", farthest sample " << d.sample
            << ", " << r.error_bound_refusals << " refusals" << std::endl;
  QMP_EXPECT(d.input_vertex <= E * (1. + 1e-9), what << ": input vertex " << d.input_vertex << " d_B from the result");
  QMP_EXPECT(d.sample <= E * (1. + 1e-9), what << ": a sample " << d.sample << " d_B from the input");

  // a negative or NaN bound is refused with a clear error, the mesh untouched
  for(const double bad : { -0.01, std::numeric_limits<double>::quiet_NaN() })
  {
    Mesh b = input;
    bool thrown = false;
    try { QMP::simplify_quad_mesh(b, QMP::parameters::target_face_count(target, QMP::parameters::max_relative_error(bad))); }
    catch(const QMP::Bad_input_error&) { thrown = true; }
    QMP_EXPECT(thrown, what << ": max_relative_error " << bad << " accepted");
    QMP_EXPECT_EQ(count_faces(b), count_faces(input), what << ": the mesh changed");
  }
}

int main()
{
  test_cube<SM>(); QMP_ALSO_ON_POLYHEDRON(test_cube<Polyhedron>());
  test_torus<SM>(); QMP_ALSO_ON_POLYHEDRON(test_torus<Polyhedron>());
  test_grid_and_genus2<SM>(); QMP_ALSO_ON_POLYHEDRON(test_grid_and_genus2<Polyhedron>());
  test_irregular<SM>(); QMP_ALSO_ON_POLYHEDRON(test_irregular<Polyhedron>());
  test_rotations<SM>(); QMP_ALSO_ON_POLYHEDRON(test_rotations<Polyhedron>());
  test_shaped_rotations<SM>(); QMP_ALSO_ON_POLYHEDRON(test_shaped_rotations<Polyhedron>());
  test_features<SM>(); QMP_ALSO_ON_POLYHEDRON(test_features<Polyhedron>());
  test_feature_guard<SM>(); QMP_ALSO_ON_POLYHEDRON(test_feature_guard<Polyhedron>());
  test_determinism_and_cancel<SM>(); QMP_ALSO_ON_POLYHEDRON(test_determinism_and_cancel<Polyhedron>());
  test_error_bound<SM>(); QMP_ALSO_ON_POLYHEDRON(test_error_bound<Polyhedron>());
  return qmp_test::report("test_qms");
}
