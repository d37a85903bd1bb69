// libassimp's scene flattened into graspkit's raw triangle list (the only file that includes
// assimp's headers, with collision.cpp for FCL's).
#include "assimp_read.hpp"

#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <assimp/Importer.hpp>

namespace graspkit::geometry {
namespace {

void collect_node(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent,
                  AssimpRead& out) {
  const aiMatrix4x4 X = parent * node->mTransformation;
  for (unsigned m = 0; m < node->mNumMeshes; ++m) {
    const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
    ++out.mesh_count;
    const int base = static_cast<int>(out.raw.vertices_m.size());
    out.imported_vertices += static_cast<int>(mesh->mNumVertices);
    for (unsigned v = 0; v < mesh->mNumVertices; ++v) {
      const aiVector3D& p = mesh->mVertices[v];
      // The node transform is applied in double (assimp's matrix is float; the product is exact
      // for the identity, which is what STL/OBJ/PLY scenes carry).
      const double x = static_cast<double>(p.x), y = static_cast<double>(p.y),
                   z = static_cast<double>(p.z);
      out.raw.vertices_m.emplace_back(X.a1 * x + X.a2 * y + X.a3 * z + X.a4,
                                      X.b1 * x + X.b2 * y + X.b3 * z + X.b4,
                                      X.c1 * x + X.c2 * y + X.c3 * z + X.c4);
    }
    for (unsigned f = 0; f < mesh->mNumFaces; ++f) {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices < 3) {
        ++out.dropped_faces;
        continue;
      }
      bool in_range = true;
      for (unsigned k = 0; k < face.mNumIndices; ++k)
        in_range = in_range && face.mIndices[k] < mesh->mNumVertices;
      if (!in_range) {
        // aiProcess_ValidateDataStructure refuses these; kept because welding would otherwise
        // drop such a face without a word.
        if (out.bad_face < 0) out.bad_face = static_cast<int>(out.raw.triangles.size());
        continue;
      }
      // A fan from the first vertex: exact for triangles and the convex polygons mesh files
      // hold. (Not assimp's aiProcess_Triangulate: it aborts on some malformed faces, found by
      // tests/fuzz/fuzz_mesh.)
      for (unsigned k = 1; k + 1 < face.mNumIndices; ++k) {
        out.raw.triangles.push_back({base + static_cast<int>(face.mIndices[0]),
                                     base + static_cast<int>(face.mIndices[k]),
                                     base + static_cast<int>(face.mIndices[k + 1])});
      }
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect_node(scene, node->mChildren[c], X, out);
}

}  // namespace

AssimpRead read_with_assimp(const std::filesystem::path& path) {
  AssimpRead out;
  Assimp::Importer importer;
  // Only ValidateDataStructure (it refuses out-of-range indices and absurd faces): assimp's
  // JoinIdenticalVertices and Triangulate spun for minutes or aborted on malformed faces (found
  // by tests/fuzz/fuzz_mesh); welding and triangulation are done here. Points and lines stay
  // 1-2 index faces and are counted as dropped.
  const aiScene* scene = importer.ReadFile(path.string(), aiProcess_ValidateDataStructure);
  if (scene == nullptr) {
    std::string why = importer.GetErrorString();
    if (why.empty()) why = "assimp could not read it";
    out.problem = "assimp: " + why;
    return out;
  }
  if ((scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE) != 0 || scene->mRootNode == nullptr ||
      scene->mNumMeshes == 0) {
    out.problem = "the file holds no mesh (empty or incomplete scene)";
    return out;
  }
  collect_node(scene, scene->mRootNode, aiMatrix4x4(), out);
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) out.face_count += scene->mMeshes[m]->mNumFaces;
  out.ok = true;
  return out;
}

}  // namespace graspkit::geometry
