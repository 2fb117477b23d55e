#include "primitives.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace lgp::render::detail {
namespace {

constexpr float kPi = 3.14159265358979f;

void push(Geometry& g, const Eigen::Vector3f& p, const Eigen::Vector3f& n, float shift = 0.f) {
  g.vertices.push_back({{p.x(), p.y(), p.z()}, {n.x(), n.y(), n.z()}, shift});
}

void triangle(Geometry& g, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  g.indices.insert(g.indices.end(), {a, b, c});
}

// Rings of a surface of revolution around z, joined quad by quad. Each ring is a polar angle
// (0 = north pole) with its shift; ring i+1 lies south of ring i, which with increasing azimuth
// makes (a, b, c) counter-clockwise seen from outside.
void revolve(Geometry& g, const std::vector<std::pair<float, float>>& rings, int slices) {
  const auto first = static_cast<std::uint32_t>(g.vertices.size());
  for (const auto& [theta, shift] : rings) {
    for (int j = 0; j <= slices; ++j) {  // the seam is duplicated so each ring closes
      const float phi = 2.f * kPi * static_cast<float>(j % slices) / static_cast<float>(slices);
      const Eigen::Vector3f n(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi),
                              std::cos(theta));
      push(g, n, n, shift);
    }
  }
  const auto stride = static_cast<std::uint32_t>(slices + 1);
  for (std::uint32_t i = 0; i + 1 < rings.size(); ++i) {
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(slices); ++j) {
      const std::uint32_t a = first + i * stride + j, b = a + stride, c = b + 1, d = a + 1;
      triangle(g, a, b, c);
      triangle(g, a, c, d);
    }
  }
}

}  // namespace

Geometry makeBox() {
  Geometry g;
  // Per face: outward normal n and tangents u, v with u x v = n.
  const Eigen::Vector3f X = Eigen::Vector3f::UnitX(), Y = Eigen::Vector3f::UnitY(),
                        Z = Eigen::Vector3f::UnitZ();
  const Eigen::Vector3f faces[6][3] = {{X, Y, Z},  {-X, Z, Y}, {Y, Z, X},
                                       {-Y, X, Z}, {Z, X, Y},  {-Z, Y, X}};
  for (const auto& [n, u, v] : faces) {
    const auto base = static_cast<std::uint32_t>(g.vertices.size());
    push(g, 0.5f * (n - u - v), n);
    push(g, 0.5f * (n + u - v), n);
    push(g, 0.5f * (n + u + v), n);
    push(g, 0.5f * (n - u + v), n);
    triangle(g, base, base + 1, base + 2);
    triangle(g, base, base + 2, base + 3);
  }
  return g;
}

Geometry makeCylinder(int segments) {
  Geometry g;
  // Side: two rings with radial normals.
  const auto side = static_cast<std::uint32_t>(g.vertices.size());
  for (float z : {0.5f, -0.5f})
    for (int j = 0; j <= segments; ++j) {
      const float phi = 2.f * kPi * static_cast<float>(j % segments) / segments;
      const Eigen::Vector3f n(std::cos(phi), std::sin(phi), 0.f);
      push(g, Eigen::Vector3f(n.x(), n.y(), z), n);
    }
  const auto stride = static_cast<std::uint32_t>(segments + 1);
  for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(segments); ++j) {
    const std::uint32_t a = side + j, b = a + stride, c = b + 1, d = a + 1;
    triangle(g, a, b, c);
    triangle(g, a, c, d);
  }
  // Caps: a fan around a centre vertex, flat normals.
  for (float z : {0.5f, -0.5f}) {
    const Eigen::Vector3f n(0.f, 0.f, z > 0 ? 1.f : -1.f);
    const auto centre = static_cast<std::uint32_t>(g.vertices.size());
    push(g, Eigen::Vector3f(0.f, 0.f, z), n);
    for (int j = 0; j < segments; ++j) {
      const float phi = 2.f * kPi * static_cast<float>(j) / segments;
      push(g, Eigen::Vector3f(std::cos(phi), std::sin(phi), z), n);
    }
    for (std::uint32_t j = 0; j < static_cast<std::uint32_t>(segments); ++j) {
      const std::uint32_t p = centre + 1 + j;
      const std::uint32_t q = centre + 1 + (j + 1) % static_cast<std::uint32_t>(segments);
      if (z > 0)
        triangle(g, centre, p, q);
      else
        triangle(g, centre, q, p);
    }
  }
  return g;
}

Geometry makeSphere(int slices, int stacks) {
  std::vector<std::pair<float, float>> rings;
  for (int i = 0; i <= stacks; ++i) rings.emplace_back(kPi * i / stacks, 0.f);
  Geometry g;
  revolve(g, rings, slices);
  return g;
}

Geometry makeCapsule(int slices, int stacks) {
  // The equator appears twice (shift +1 then -1): the quads between the copies are the body.
  const int half = std::max(stacks / 2, 1);
  std::vector<std::pair<float, float>> rings;
  for (int i = 0; i <= half; ++i) rings.emplace_back(0.5f * kPi * i / half, 1.f);
  for (int i = 0; i <= half; ++i) rings.emplace_back(0.5f * kPi * (1.f + float(i) / half), -1.f);
  Geometry g;
  revolve(g, rings, slices);
  return g;
}

Geometry makeFlatMesh(const MeshData& mesh) {
  Geometry g;
  const int n = static_cast<int>(mesh.vertices.size());
  g.vertices.reserve(mesh.triangles.size() * 3);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const Eigen::Vector3i& tri = mesh.triangles[t];
    if ((tri.array() < 0).any() || (tri.array() >= n).any())
      throw std::invalid_argument("addMesh: triangle " + std::to_string(t) +
                                  " has an index outside 0.." + std::to_string(n - 1));
    const Eigen::Vector3f &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]],
                          &c = mesh.vertices[tri[2]];
    Eigen::Vector3f normal = (b - a).cross(c - a);
    // Degenerate triangles still draw (as lines at most); give them some normal.
    normal = normal.norm() > 1e-12f ? normal.normalized() : Eigen::Vector3f::UnitZ();
    const auto base = static_cast<std::uint32_t>(g.vertices.size());
    for (const Eigen::Vector3f* p : {&a, &b, &c}) push(g, *p, normal);
    triangle(g, base, base + 1, base + 2);
  }
  return g;
}

}  // namespace lgp::render::detail
