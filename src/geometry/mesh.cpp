// Triangle meshes through CGAL 5.5 (header-only, Debian's libcgal-dev): reading, repair,
// the AABB tree, point-in-mesh and distance, and the cross-section by a plane y = const for
// 2D scenes. See include/tsunagi/mesh.hpp.
#include "tsunagi/mesh.hpp"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace tsunagi {

namespace {
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Mesh = CGAL::Surface_mesh<Point>;
using Side = CGAL::Side_of_triangle_mesh<Mesh, K>;
using Tree = Side::AABB_tree;
using Segment = K::Segment_3;
using Segments = std::vector<Segment>;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, Segments::const_iterator>>>;
namespace PMP = CGAL::Polygon_mesh_processing;

Vec3 rotate(const Vec3& p, const Vec3& degrees) {
  constexpr double rad = 3.14159265358979323846 / 180.0;
  Vec3 q = p;
  const double ax = degrees.x * rad, ay = degrees.y * rad, az = degrees.z * rad;
  if (ax != 0) q = {q.x, std::cos(ax) * q.y - std::sin(ax) * q.z, std::sin(ax) * q.y + std::cos(ax) * q.z};
  if (ay != 0) q = {std::cos(ay) * q.x + std::sin(ay) * q.z, q.y, -std::sin(ay) * q.x + std::cos(ay) * q.z};
  if (az != 0) q = {std::cos(az) * q.x - std::sin(az) * q.y, std::sin(az) * q.x + std::cos(az) * q.y, q.z};
  return q;
}
}  // namespace

struct SurfaceMesh::Impl {
  Mesh mesh;
  std::unique_ptr<Tree> tree;
  std::unique_ptr<Side> side;
  std::size_t border = 0;
  double volume = 0;
  Vec3 centroid;
};

SurfaceMesh::SurfaceMesh(std::unique_ptr<Impl> impl, std::string name) : impl_(std::move(impl)), name_(std::move(name)) {
  lo_ = {1e300, 1e300, 1e300};
  hi_ = {-1e300, -1e300, -1e300};
  for (auto v : impl_->mesh.vertices()) {
    const Point& p = impl_->mesh.point(v);
    for (int k = 0; k < 3; ++k) {
      lo_[k] = std::min(lo_[k], p[k]);
      hi_[k] = std::max(hi_[k], p[k]);
    }
  }
}
SurfaceMesh::~SurfaceMesh() = default;

namespace {
std::shared_ptr<const SurfaceMesh> build(std::vector<Point> points, std::vector<std::vector<std::size_t>> polygons,
                                         const std::string& name) {
  if (polygons.empty()) throw MeshError("mesh '" + name + "' has no triangles");
  PMP::repair_polygon_soup(points, polygons);
  if (polygons.empty()) throw MeshError("mesh '" + name + "' has no triangles that are not degenerate");
  PMP::orient_polygon_soup(points, polygons);  // false: non-manifold; the mesh is then not closed
  auto impl = std::make_unique<SurfaceMesh::Impl>();
  Mesh& m = impl->mesh;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, m);
  if (!CGAL::is_triangle_mesh(m)) PMP::triangulate_faces(m);
  for (auto h : m.halfedges())
    if (m.is_border(h)) ++impl->border;
  const bool closed = impl->border == 0 && CGAL::is_closed(m);
  if (closed) PMP::orient_to_bound_a_volume(m);
  // Volume and its centre by the divergence theorem: tetrahedra from a vertex of the mesh
  // (not the origin, which may be far away and cost digits).
  const Point o = m.point(*m.vertices().begin());
  double v = 0;
  Vec3 c{};
  for (auto f : m.faces()) {
    auto h = m.halfedge(f);
    const K::Vector_3 a = m.point(m.source(h)) - o;
    const K::Vector_3 b = m.point(m.target(h)) - o;
    const K::Vector_3 d = m.point(m.target(m.next(h))) - o;
    const double t = (a.x() * (b.y() * d.z() - b.z() * d.y()) - a.y() * (b.x() * d.z() - b.z() * d.x()) +
                      a.z() * (b.x() * d.y() - b.y() * d.x())) / 6.0;
    v += t;
    c += (t / 4.0) * Vec3{a.x() + b.x() + d.x(), a.y() + b.y() + d.y(), a.z() + b.z() + d.z()};
  }
  impl->volume = std::fabs(v);
  impl->centroid = Vec3{o.x(), o.y(), o.z()} + (v != 0 ? (1.0 / v) * c : Vec3{});
  impl->tree = std::make_unique<Tree>(faces(m).first, faces(m).second, m);
  impl->tree->accelerate_distance_queries();
  if (closed) impl->side = std::make_unique<Side>(*impl->tree);
  return std::make_shared<const SurfaceMesh>(std::move(impl), name);
}
}  // namespace

std::shared_ptr<const SurfaceMesh> SurfaceMesh::load(const std::string& path, const MeshPlacement& placement) {
  std::string ext = path.substr(path.find_last_of('.') == std::string::npos ? path.size() : path.find_last_of('.'));
  for (auto& ch : ext) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (ext != ".stl" && ext != ".obj")
    throw MeshError("mesh file '" + path + "': unsupported format '" + ext + "' (give .stl, binary or ASCII, or .obj)");
  {
    std::ifstream probe(path, std::ios::binary);
    if (!probe) throw MeshError("cannot read mesh file '" + path + "' (it does not exist or is not readable)");
    probe.seekg(0, std::ios::end);
    if (probe.tellg() <= 0) throw MeshError("mesh file '" + path + "' is empty");
  }
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  bool ok = false;
  try {
    ok = CGAL::IO::read_polygon_soup(path, points, polygons);
  } catch (const std::exception& e) {
    throw MeshError("mesh file '" + path + "' cannot be parsed: " + e.what());
  }
  if (!ok) throw MeshError("mesh file '" + path + "' cannot be parsed as " + ext.substr(1) + " (CGAL's reader refused it)");
  for (auto& p : points) {
    Vec3 q{p.x(), p.y(), p.z()};
    q = rotate(placement.scale * q, placement.rotateDegrees) + placement.translate;
    p = Point(q.x, q.y, q.z);
  }
  return build(std::move(points), std::move(polygons), path);
}

std::shared_ptr<const SurfaceMesh> SurfaceMesh::fromTriangles(const std::vector<Vec3>& vertices,
                                                              const std::vector<std::array<std::size_t, 3>>& triangles,
                                                              const std::string& name) {
  std::vector<Point> points;
  for (const auto& v : vertices) points.emplace_back(v.x, v.y, v.z);
  std::vector<std::vector<std::size_t>> polygons;
  for (const auto& t : triangles) polygons.push_back({t[0], t[1], t[2]});
  return build(std::move(points), std::move(polygons), name);
}

std::size_t SurfaceMesh::triangles() const { return impl_->mesh.number_of_faces(); }
std::size_t SurfaceMesh::vertices() const { return impl_->mesh.number_of_vertices(); }
std::size_t SurfaceMesh::borderEdges() const { return impl_->border; }
bool SurfaceMesh::closed() const { return impl_->side != nullptr; }
double SurfaceMesh::volume() const { return impl_->volume; }
Vec3 SurfaceMesh::centroid() const { return impl_->centroid; }

bool SurfaceMesh::inside(const Vec3& p) const {
  if (!impl_->side) return false;
  return (*impl_->side)(Point(p.x, p.y, p.z)) != CGAL::ON_UNBOUNDED_SIDE;
}

double SurfaceMesh::distance(const Vec3& p) const {
  return std::sqrt(impl_->tree->squared_distance(Point(p.x, p.y, p.z)));
}

bool SurfaceMesh::touchesCube(const Vec3& p, double h) const {
  return impl_->tree->do_intersect(CGAL::Bbox_3(p.x - h, p.y - h, p.z - h, p.x + h, p.y + h, p.z + h));
}

double SurfaceMesh::distanceWithin(const Vec3& p, double limit) const {
  if (!touchesCube(p, limit)) return std::numeric_limits<double>::infinity();
  return distance(p);
}

// ---- the cross-section by a plane y = const ----

struct MeshSection::Impl {
  Segments segments;  // in the plane; the tree holds iterators into it: filled before the tree
  std::unique_ptr<SegmentTree> tree;
  double area = 0;
  Vec3 centroid;
};

MeshSection::MeshSection(std::unique_ptr<Impl> impl, std::shared_ptr<const SurfaceMesh> mesh, double y)
    : impl_(std::move(impl)), mesh_(std::move(mesh)), y_(y) {
  lo_ = {1e300, 0, 1e300};
  hi_ = {-1e300, 0, -1e300};
  for (const Segment& g : impl_->segments)
    for (const Point& q : {g.source(), g.target()})
      for (int k : {0, 2}) {
        lo_[k] = std::min(lo_[k], q[k]);
        hi_[k] = std::max(hi_[k], q[k]);
      }
}
MeshSection::~MeshSection() = default;

std::shared_ptr<const MeshSection> SurfaceMesh::section(const std::shared_ptr<const SurfaceMesh>& mesh, double y) {
  auto impl = std::make_unique<MeshSection::Impl>();
  const Mesh& m = mesh->impl_->mesh;
  // Each triangle that crosses the plane gives one segment, between the crossings of its two
  // edges whose ends lie on opposite sides. A vertex exactly in the plane counts as above it
  // (a symbolic perturbation: the cut is the limit of cuts just below y), so every triangle
  // crosses by exactly two edges or not at all, also an icosphere cut through its equator's
  // vertices or a box through a face. A crossing is computed from the edge's lower end to its
  // upper one, so the two triangles of an edge get the same point, bit for bit, and the
  // segments close into loops. (CGAL's Polygon_mesh_slicer does the same and joins the loops;
  // its Boost graph code does not compile cleanly under -Wall with GCC 12.)
  auto above = [&](const Point& q) { return q.y() >= y; };
  auto crossing = [&](const Point& a, const Point& b) {
    const Point& lo = above(a) ? b : a;
    const Point& hi = above(a) ? a : b;
    if (hi.y() == y) return Point(hi.x(), y, hi.z());  // the vertex itself, not a rounding of it
    const double t = (y - lo.y()) / (hi.y() - lo.y());
    return Point(lo.x() + t * (hi.x() - lo.x()), y, lo.z() + t * (hi.z() - lo.z()));
  };
  bool origin = false;
  double ox = 0, oz = 0, a2 = 0, cx = 0, cz = 0;
  if (mesh->lo().y <= y && y <= mesh->hi().y) {
    for (auto f : m.faces()) {
      // Walking the face's edges in its (outward, counter-clockwise) order, the segment runs
      // from the edge that goes down through the plane to the one that comes back up: the
      // neighbour across an edge walks it the other way, so the segments chain head to tail
      // and the loops are oriented by the surface (a hole runs against its outer loop).
      Point from, to;
      int found = 0;
      for (auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        const Point& a = m.point(m.source(h));
        const Point& b = m.point(m.target(h));
        if (above(a) == above(b)) continue;
        if (above(a)) from = crossing(a, b);
        else to = crossing(a, b);
        ++found;
      }
      if (found != 2 || from == to) continue;  // not crossing, or through a vertex only
      impl->segments.emplace_back(from, to);
      // Area and centroid by the shoelace formula in (x, z), about the first point (digits,
      // as for the volume): the loops' orientation gives holes the other sign.
      if (!origin) { ox = from.x(); oz = from.z(); origin = true; }
      const double xa = from.x() - ox, za = from.z() - oz, xb = to.x() - ox, zb = to.z() - oz;
      const double c = xa * zb - xb * za;
      a2 += c;
      cx += (xa + xb) * c;
      cz += (za + zb) * c;
    }
  }
  impl->area = std::fabs(0.5 * a2);
  impl->centroid = a2 != 0 ? Vec3{ox + cx / (3 * a2), 0.0, oz + cz / (3 * a2)} : Vec3{};
  if (!impl->segments.empty()) {
    impl->tree = std::make_unique<SegmentTree>(impl->segments.cbegin(), impl->segments.cend());
    impl->tree->accelerate_distance_queries();
  }
  return std::make_shared<const MeshSection>(std::move(impl), mesh, y);
}

bool MeshSection::empty() const {
  // A plane that only grazes the mesh (along an edge, through a vertex) encloses nothing.
  const double extent = std::max(hi_.x - lo_.x, hi_.z - lo_.z);
  return impl_->segments.empty() || !(impl_->area > 1e-12 * extent * extent);
}
std::size_t MeshSection::segments() const { return impl_->segments.size(); }
double MeshSection::area() const { return impl_->area; }
Vec3 MeshSection::centroid() const { return impl_->centroid; }

bool MeshSection::inside(const Vec3& p) const { return mesh_->inside({p.x, y_, p.z}); }

bool MeshSection::touchesSquare(const Vec3& p, double h) const {
  if (!impl_->tree) return false;
  return impl_->tree->do_intersect(CGAL::Bbox_3(p.x - h, y_ - h, p.z - h, p.x + h, y_ + h, p.z + h));
}

double MeshSection::distanceWithin(const Vec3& p, double limit) const {
  if (!touchesSquare(p, limit)) return std::numeric_limits<double>::infinity();
  // The segments lie in the plane and so does the query point: the distance is the plane's.
  return std::sqrt(impl_->tree->squared_distance(Point(p.x, y_, p.z)));
}

}  // namespace tsunagi
