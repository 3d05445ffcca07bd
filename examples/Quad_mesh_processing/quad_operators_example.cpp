// SPDX-License-Identifier: GPL-3.0-or-later
// The six transactional quad-mesh operators, each applied once to a copy of
// the same generated mesh (the surface of the unit cube, 4 x 4 quads per
// side; a 2 x 2 x 2 cube for the self-intersecting polychord): faces, vertices
// and the valence histogram before and after, and a
// validity check of the result; one refused call shows that a refusal leaves
// the mesh unchanged. Returns 1 if an operator is refused where it should
// apply, leaves an invalid mesh, or changes the mesh when it refuses.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>

#include <CGAL/Quad_mesh_processing/collapse_diagonal.h>
#include <CGAL/Quad_mesh_processing/collapse_polychord.h>
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/merge_quad_edge.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/pillow_edge_loop.h>
#include <CGAL/Quad_mesh_processing/polychords.h>
#include <CGAL/Quad_mesh_processing/remove_doublets.h>
#include <CGAL/Quad_mesh_processing/split_polychord.h>

#include <cstdio>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Halfedge_index halfedge_descriptor;
namespace QMP = CGAL::Quad_mesh_processing;

// "valence:count" for every valence present, e.g. "3:8 4:90"
std::string valence_histogram(const Mesh& m)
{
  std::map<std::size_t, std::size_t> h;
  for(Mesh::Vertex_index v : vertices(m)) ++h[degree(v, m)];
  std::ostringstream os;
  for(const auto& x : h) os << (os.tellp() > 0 ? " " : "") << x.first << ":" << x.second;
  return os.str();
}

// The halfedge from the vertex at p to the vertex at q (the generated
// coordinates are multiples of 1/4, exact in double precision).
halfedge_descriptor find_halfedge(const Mesh& m, const Point& p, const Point& q)
{
  for(halfedge_descriptor h : halfedges(m))
    if(m.point(source(h, m)) == p && m.point(target(h, m)) == q) return h;
  return Mesh::null_halfedge();
}

// A halfedge h of a face with source(h) at p and the opposite corner target(next(h)) at q.
halfedge_descriptor find_diagonal(const Mesh& m, const Point& p, const Point& q)
{
  for(halfedge_descriptor h : halfedges(m))
    if(!is_border(h, m) && m.point(source(h, m)) == p && m.point(target(next(h, m), m)) == q) return h;
  return Mesh::null_halfedge();
}

int main()
{
  Mesh cube;
  QMP::make_quad_cube(4, cube); // 96 quads, 98 vertices

  const Point top_center(0.5, 0.5, 1.), top_right(0.75, 0.5, 1.);
  struct Step
  {
    const char* name;
    std::function<bool(Mesh&)> prepare; // optional change before the operator (not an operator)
    std::function<QMP::Operation_result(Mesh&)> apply;
    bool expect_refusal;
  };
  const std::vector<Step> steps = {
    { "collapse_polychord", nullptr,
      [&](Mesh& m) { // the ring of 16 quads crossing the edge (0.5,0.5,1)-(0.75,0.5,1)
        return QMP::collapse_polychord(find_halfedge(m, top_center, top_right), m); }, false },
    { "collapse_polychord",
      [&](Mesh& m) { // a self-intersecting polychord: the 2 x 2 x 2 cube after a diagonal collapse at a corner
        QMP::make_quad_cube(2, m);
        return bool(QMP::collapse_diagonal(find_diagonal(m, Point(0., 0., 0.), Point(0.5, 0.5, 0.)), m));
      },
      [&](Mesh& m) { // its polychord through the edge (0,0,0.5)-(0,0.5,0.5) crosses one quad twice
        const halfedge_descriptor h = find_halfedge(m, Point(0., 0., 0.5), Point(0., 0.5, 0.5));
        if(h == Mesh::null_halfedge() || !QMP::polychord(h, m).is_self_intersecting)
          return QMP::Operation_result(QMP::Operation_status::invalid_input, "expected a self-intersecting polychord");
        return QMP::collapse_polychord(h, m);
      }, false },
    { "collapse_diagonal", nullptr,
      [&](Mesh& m) { // merge (0.5,0.5,1) with the opposite corner (0.75,0.75,1) of their quad
        return QMP::collapse_diagonal(find_diagonal(m, top_center, Point(0.75, 0.75, 1.)), m); }, false },
    { "remove_doublets",
      [&](Mesh& m) { // make a doublet: split a quad (a,b,c,d) into (a,b,c,v), (c,d,a,v), v on the diagonal
        const halfedge_descriptor h = find_diagonal(m, Point(0.25, 0.25, 1.), top_center);
        if(h == Mesh::null_halfedge()) return false;
        const Point a = m.point(source(h, m)), c = m.point(target(next(h, m), m));
        const halfedge_descriptor d = CGAL::Euler::split_face(prev(h, m), next(h, m), m); // edge (a, c)
        const halfedge_descriptor hv = CGAL::Euler::split_edge(d, m); // its midpoint v, of valence 2
        m.point(target(hv, m)) = CGAL::midpoint(a, c);
        return true;
      },
      [&](Mesh& m) {
        const std::size_t n = QMP::remove_doublets(m);
        return n == 1 ? QMP::Operation_result()
                      : QMP::Operation_result(QMP::Operation_status::degenerate, "expected to remove one doublet");
      }, false },
    { "merge_quad_edge", nullptr,
      [&](Mesh& m) { // qeMerge of the two quads of the edge from the middle of a cube edge, (0.5,0,1)-(0.5,0.25,1)
        return QMP::merge_quad_edge(find_halfedge(m, Point(0.5, 0., 1.), Point(0.5, 0.25, 1.)), m); }, false },
    { "merge_quad_edge", nullptr,
      [&](Mesh& m) { // the same in the middle of a flat side, (0.5,0.5,1)-(0.75,0.5,1): the re-quadrangulated
                     // one-rings would have straight angles, so the operator refuses and changes nothing
        return QMP::merge_quad_edge(find_halfedge(m, top_center, top_right), m); }, true },
    { "split_polychord", nullptr,
      [&](Mesh& m) { // the ring of 16 quads crossing the edge (0.5,0.5,1)-(0.75,0.5,1)
        return QMP::split_polychord(find_halfedge(m, top_center, top_right), m); }, false },
    { "pillow_edge_loop", nullptr,
      [&](Mesh& m) { // the closed loop of 16 edges at height 0.5, walked straight across valence-4 vertices
        std::vector<halfedge_descriptor> loop;
        const halfedge_descriptor h0 = find_halfedge(m, Point(0., 0., 0.5), Point(0.25, 0., 0.5));
        halfedge_descriptor h = h0;
        do
        {
          loop.push_back(h);
          h = next(opposite(next(h, m), m), m); // the edge opposite to h at target(h)
        } while(h != h0 && loop.size() <= 16);
        return QMP::pillow_edge_loop(loop, m);
      }, false },
  };

  std::printf("%-20s %12s %12s  %-22s %-26s %s\n", "operator", "faces", "vertices", "valences before",
              "valences after", "as expected");
  int failures = 0;
  for(const Step& s : steps)
  {
    Mesh m = cube;
    if(s.prepare && !s.prepare(m)) { std::printf("%s: cannot prepare the input\n", s.name); ++failures; continue; }
    const std::size_t f0 = m.number_of_faces(), v0 = m.number_of_vertices();
    const std::string h0 = valence_histogram(m);
    const long euler0 = QMP::check_mesh_validity(m).euler_characteristic;
    const std::vector<Point> points0(m.points().begin(), m.points().end());
    const QMP::Operation_result r = s.apply(m);
    const QMP::Mesh_validity mv = QMP::check_mesh_validity(m);
    // an applied operation leaves a valid quad mesh of the same topology; a refused one changes nothing
    const bool unchanged = m.number_of_faces() == f0 && m.number_of_vertices() == v0 &&
                           std::vector<Point>(m.points().begin(), m.points().end()) == points0;
    const bool ok = s.expect_refusal ? (!r && unchanged) : (bool(r) && mv.is_valid_quad_mesh() && mv.euler_characteristic == euler0);
    std::printf("%-20s %5zu -> %-4zu %5zu -> %-4zu  %-22s %-26s %s\n", s.name, f0, std::size_t(m.number_of_faces()), v0,
                std::size_t(m.number_of_vertices()), h0.c_str(), valence_histogram(m).c_str(), ok ? "yes" : "NO");
    if(!r) std::printf("  refused (%s), mesh %s: %s\n", QMP::to_string(r.status()), unchanged ? "unchanged" : "CHANGED",
                       r.message().c_str());
    else if(!mv.is_valid_quad_mesh()) std::printf("  invalid result: %s\n", mv.first_problem().c_str());
    if(!ok) ++failures;
  }
  return failures == 0 ? 0 : 1;
}
