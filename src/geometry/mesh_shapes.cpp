#include "tsunagi/mesh_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <map>
#include <utility>

namespace tsunagi {

Triangles boxTriangles(const Vec3& lo, const Vec3& hi) {
  Triangles t;
  for (int i = 0; i < 8; ++i) t.vertices.push_back({i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z});
  // Two triangles per face, counter-clockwise seen from outside.
  const std::size_t q[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : q) {
    t.faces.push_back({f[0], f[1], f[2]});
    t.faces.push_back({f[0], f[2], f[3]});
  }
  return t;
}

Triangles sphereTriangles(const Vec3& center, double radius, int level) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<Vec3> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                         {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<std::size_t, 3>> f = {
      {0, 11, 5}, {0, 5, 1}, {0, 1, 7}, {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
      {3, 9, 4}, {3, 4, 2}, {3, 2, 6}, {3, 6, 8}, {3, 8, 9}, {4, 9, 5}, {2, 4, 11}, {6, 2, 10}, {8, 6, 7}, {9, 8, 1}};
  auto unit = [](Vec3 a) { const double n = std::sqrt(a.x * a.x + a.y * a.y + a.z * a.z); return (1.0 / n) * a; };
  for (auto& p : v) p = unit(p);
  for (int l = 0; l < level; ++l) {
    std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
    auto middle = [&](std::size_t a, std::size_t b) {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(unit(0.5 * (v[a] + v[b])));
      return mid[key] = v.size() - 1;
    };
    std::vector<std::array<std::size_t, 3>> next;
    for (const auto& t : f) {
      const std::size_t a = middle(t[0], t[1]), b = middle(t[1], t[2]), c = middle(t[2], t[0]);
      next.push_back({t[0], a, c});
      next.push_back({t[1], b, a});
      next.push_back({t[2], c, b});
      next.push_back({a, b, c});
    }
    f = std::move(next);
  }
  Triangles t;
  for (const auto& p : v) t.vertices.push_back(center + radius * p);
  t.faces = std::move(f);
  return t;
}

Triangles cylinderTriangles(const Vec3& center, double radius, double length, int axis, int sides) {
  // Built about the local axis w, then (u, v, w) mapped to (x, y, z) by a cyclic permutation,
  // which keeps the faces' outward orientation.
  auto place = [&](double u, double v, double w) {
    Vec3 q;
    q[(axis + 1) % 3] = u;
    q[(axis + 2) % 3] = v;
    q[axis] = w;
    return center + q;
  };
  Triangles t;
  const double h = 0.5 * length;
  for (int i = 0; i < sides; ++i) {
    const double a = 2 * 3.14159265358979323846 * i / sides;
    t.vertices.push_back(place(radius * std::cos(a), radius * std::sin(a), -h));  // 2i: bottom ring
    t.vertices.push_back(place(radius * std::cos(a), radius * std::sin(a), h));   // 2i + 1: top ring
  }
  const std::size_t bottom = t.vertices.size(), top = bottom + 1;
  t.vertices.push_back(place(0, 0, -h));
  t.vertices.push_back(place(0, 0, h));
  for (int i = 0; i < sides; ++i) {
    const std::size_t b0 = 2 * i, t0 = b0 + 1, b1 = 2 * ((i + 1) % sides), t1 = b1 + 1;
    t.faces.push_back({b0, b1, t1});
    t.faces.push_back({b0, t1, t0});
    t.faces.push_back({bottom, b1, b0});
    t.faces.push_back({top, t0, t1});
  }
  return t;
}

bool writeStl(const std::string& path, const Triangles& t, bool binary) {
  std::ofstream out(path, binary ? std::ios::binary : std::ios::out);
  if (!out) return false;
  auto normal = [&](const std::array<std::size_t, 3>& f) {
    const Vec3 a = t.vertices[f[1]] - t.vertices[f[0]], b = t.vertices[f[2]] - t.vertices[f[0]];
    Vec3 n{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    const double len = std::sqrt(n.x * n.x + n.y * n.y + n.z * n.z);
    return len > 0 ? (1.0 / len) * n : n;
  };
  if (binary) {
    char header[80] = "tsunagi mesh_shapes";
    out.write(header, 80);
    const std::uint32_t n = static_cast<std::uint32_t>(t.faces.size());
    out.write(reinterpret_cast<const char*>(&n), 4);
    for (const auto& f : t.faces) {
      const Vec3 nn = normal(f);
      float rec[12] = {float(nn.x), float(nn.y), float(nn.z)};
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k) rec[3 + 3 * c + k] = static_cast<float>(t.vertices[f[c]][k]);
      out.write(reinterpret_cast<const char*>(rec), sizeof rec);
      const std::uint16_t attr = 0;
      out.write(reinterpret_cast<const char*>(&attr), 2);
    }
  } else {
    out.precision(17);
    out << "solid tsunagi\n";
    for (const auto& f : t.faces) {
      const Vec3 nn = normal(f);
      out << "  facet normal " << nn.x << ' ' << nn.y << ' ' << nn.z << "\n    outer loop\n";
      for (int c = 0; c < 3; ++c)
        out << "      vertex " << t.vertices[f[c]].x << ' ' << t.vertices[f[c]].y << ' ' << t.vertices[f[c]].z << "\n";
      out << "    endloop\n  endfacet\n";
    }
    out << "endsolid tsunagi\n";
  }
  return static_cast<bool>(out);
}

}  // namespace tsunagi
