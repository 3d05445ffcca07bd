// SPDX-License-Identifier: GPL-3.0-or-later
//
// The open-addressing hash map of the operator plans (internal/Operators/Flat_hash_map.h)
// against std::unordered_map: random insertions and lookups with a fixed seed, with
// integer keys and with the vertex descriptors of both mesh types (Surface_mesh indices
// are consecutive integers, Polyhedron_3 handles are pointers), including clear() and
// reuse, growth, and the early exit of all_of().

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/internal/Operators/Flat_hash_map.h>

#include <cstdint>
#include <random>
#include <unordered_map>
#include <vector>

namespace QMP = CGAL::Quad_mesh_processing;
using QMP::internal::Operators::Flat_hash_map;
using namespace qmp_test;

// The same random operations on the map and on std::unordered_map; every answer compared.
template <typename Key>
void compare_with_std(const std::vector<Key>& universe, std::size_t rounds, std::uint32_t seed, const std::string& what)
{
  std::mt19937 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, universe.size() - 1);
  Flat_hash_map<Key, int> map;
  std::size_t mismatches = 0, checked = 0;
  for(std::size_t round = 0; round < rounds; ++round)
  {
    std::unordered_map<Key, int> ref;
    map.clear();
    QMP_EXPECT(map.empty() && map.size() == 0 && map.find(universe[0]) == nullptr, what << ": clear() empties the map");
    // a round inserts up to 4x the universe size tries (many repeated keys), growing the table
    const std::size_t n = 1 + pick(rng) % (4 * universe.size());
    for(std::size_t i = 0; i < n; ++i)
    {
      const Key k = universe[pick(rng)];
      const int v = int(rng() % 1000);
      const auto r = map.emplace(k, v);
      const auto s = ref.emplace(k, v);
      ++checked;
      if(r.second != s.second || *r.first != s.first->second) ++mismatches;
      if(rng() % 4 == 0) { map[k] += 1; ref[k] += 1; }
    }
    if(map.size() != ref.size()) ++mismatches;
    for(const Key& k : universe)
    {
      const int* a = map.find(k);
      const auto b = ref.find(k);
      ++checked;
      if((a == nullptr) != (b == ref.end()) || (a && *a != b->second)) ++mismatches;
      if(map.contains(k) != (b != ref.end())) ++mismatches;
    }
    std::size_t visited = 0;
    map.all_of([&](const Key& k, int v) {
      ++visited;
      const auto b = ref.find(k);
      if(b == ref.end() || b->second != v) ++mismatches;
      return true;
    });
    if(visited != ref.size()) ++mismatches;
    if(!ref.empty())
    {
      std::size_t calls = 0;
      const bool all = map.all_of([&](const Key&, int) { return ++calls < 1; });
      QMP_EXPECT(!all && calls == 1, what << ": all_of() stops at the first false");
    }
  }
  QMP_EXPECT_EQ(mismatches, std::size_t(0), what << ": answers differ from std::unordered_map (" << checked << " checked)");
}

template <class Mesh>
void test_descriptors()
{
  Mesh m;
  QMP::make_quad_torus(24, 16, m);
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> vs(vertices(m).begin(), vertices(m).end());
  compare_with_std(vs, 60, 7u, std::string("vertex descriptors, ") + mesh_name<Mesh>());
}

void test_integers()
{
  // directed id pairs as the plans key them, and consecutive integers
  std::vector<std::uint64_t> pairs, ints;
  for(std::uint64_t u = 0; u < 40; ++u)
    for(std::uint64_t v = 0; v < 40; ++v)
      if(u != v) pairs.push_back((u << 32) | v);
  for(std::uint64_t i = 0; i < 3000; ++i) ints.push_back(i);
  compare_with_std(pairs, 200, 11u, "directed id pairs");
  compare_with_std(ints, 100, 13u, "consecutive integers");
}

int main()
{
  test_integers();
  test_descriptors<SM>();
  QMP_ALSO_ON_POLYHEDRON(test_descriptors<Polyhedron>());
  return qmp_test::report("test_operators_flat_map");
}
