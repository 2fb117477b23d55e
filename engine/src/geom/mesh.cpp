// Mesh loading: the only file that includes assimp.
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>
#include <filesystem>
#include <utility>
#include <vector>

#include "lgp/core/error.hpp"
#include "lgp/core/input_file.hpp"
#include "lgp/geom/shape.hpp"

namespace lgp::geom {
namespace {

// Appends every mesh of the node tree, transformed into the scene root frame. An explicit stack:
// the depth of the node tree is the file's (formats such as COLLADA nest nodes freely).
void collect(const aiScene* scene, const Vec3& scale, TriangleMesh& out) {
  const bool mirror = scale.prod() < 0;
  std::vector<std::pair<const aiNode*, aiMatrix4x4>> stack{{scene->mRootNode, aiMatrix4x4()}};
  while (!stack.empty()) {
    const auto [node, parent] = stack.back();
    stack.pop_back();
    const aiMatrix4x4 T = parent * node->mTransformation;
    for (unsigned m = 0; m < node->mNumMeshes; ++m) {
      if (node->mMeshes[m] >= scene->mNumMeshes) continue;
      const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
      const int base = static_cast<int>(out.vertices.size());
      for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
        const aiVector3D p = T * mesh->mVertices[v];
        out.vertices.emplace_back(scale.x() * p.x, scale.y() * p.y, scale.z() * p.z);
      }
      for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
        const aiFace& face = mesh->mFaces[f];
        if (face.mNumIndices != 3) continue;  // points and lines after triangulation
        const int a = base + static_cast<int>(face.mIndices[0]);
        const int b = base + static_cast<int>(face.mIndices[1]);
        const int c = base + static_cast<int>(face.mIndices[2]);
        if (mirror)
          out.triangles.emplace_back(a, c, b);
        else
          out.triangles.emplace_back(a, b, c);
      }
      if (out.triangles.size() > kMaxMeshTriangles) return;  // reported by the caller
    }
    for (unsigned c = node->mNumChildren; c-- > 0;) stack.emplace_back(node->mChildren[c], T);
  }
}

}  // namespace

namespace {

// Our conversion of what assimp read: triangles only, indices checked, vertices finite.
std::shared_ptr<const TriangleMesh> convert(const aiScene* scene, const Assimp::Importer& importer,
                                            const std::string& name, const Vec3& scale) {
  if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
    throw InputError(name, 0, 0, "mesh",
                     std::string("unreadable mesh: ") + printable(importer.GetErrorString(), 200));
  std::size_t faces = 0;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) faces += scene->mMeshes[m]->mNumFaces;
  if (faces > kMaxMeshTriangles)
    throw InputError(name, 0, 0, "mesh",
                     "the mesh has " + std::to_string(faces) + " faces; the limit is " +
                         std::to_string(kMaxMeshTriangles) + " triangles");
  auto mesh = std::make_shared<TriangleMesh>();
  mesh->source = name;
  collect(scene, scale, *mesh);
  if (mesh->triangles.empty()) throw InputError(name, 0, 0, "mesh", "mesh has no triangles");
  if (mesh->triangles.size() > kMaxMeshTriangles)
    throw InputError(name, 0, 0, "mesh",
                     "the mesh has " + std::to_string(mesh->triangles.size()) +
                         " triangles; the limit is " + std::to_string(kMaxMeshTriangles));
  for (const Vec3& v : mesh->vertices)
    if (!v.allFinite()) throw InputError(name, 0, 0, "mesh", "a vertex is not a finite number");
  const int n = static_cast<int>(mesh->vertices.size());
  for (const auto& t : mesh->triangles)
    for (int k = 0; k < 3; ++k)
      if (t[k] < 0 || t[k] >= n)
        throw InputError(name, 0, 0, "mesh", "a face refers to a vertex that does not exist");
  return mesh;
}

constexpr unsigned kImportSteps =
    aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;

}  // namespace

std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path, double scale) {
  return loadMesh(path, Vec3::Constant(scale));
}

std::shared_ptr<const TriangleMesh> loadMesh(const std::string& path, const Vec3& scale) {
  const std::string is = describeNonRegularFile(path);
  if (!is.empty()) throw InputError(path, 0, 0, "mesh", "the mesh file " + is);
  std::error_code ec;
  const auto bytes = std::filesystem::file_size(path, ec);
  if (!ec && bytes > kMaxMeshBytes)
    throw InputError(path, 0, 0, "mesh", tooLargeMessage(bytes, kMaxMeshBytes));
  Assimp::Importer importer;
  return convert(importer.ReadFile(path, kImportSteps), importer, path, scale);
}

std::shared_ptr<const TriangleMesh> loadMeshFromMemory(const std::string& data,
                                                       const std::string& formatHint,
                                                       const std::string& name, double scale) {
  if (data.size() > kMaxMeshBytes)
    throw InputError(name, 0, 0, "mesh", tooLargeMessage(data.size(), kMaxMeshBytes));
  Assimp::Importer importer;
  return convert(
      importer.ReadFileFromMemory(data.data(), data.size(), kImportSteps, formatHint.c_str()),
      importer, name, Vec3::Constant(scale));
}

}  // namespace lgp::geom
