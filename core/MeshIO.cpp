#include "core/MeshIO.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <algorithm>
#include <cctype>
#include <sstream>

#include "core/AtomicFile.h"
#include "core/Errors.h"

namespace unbolt {

namespace {
void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, std::vector<Mesh>& out) {
    const aiMatrix4x4 tf = parent * node->mTransformation;
    for (unsigned int m = 0; m < node->mNumMeshes; ++m) {
        const aiMesh* mesh = scene->mMeshes[node->mMeshes[m]];
        if (!(mesh->mPrimitiveTypes & aiPrimitiveType_TRIANGLE)) continue;
        Mesh object;
        object.vertices.reserve(mesh->mNumVertices);
        for (unsigned int v = 0; v < mesh->mNumVertices; ++v) {
            const aiVector3D p = tf * mesh->mVertices[v];
            object.vertices.emplace_back(p.x, p.y, p.z);
        }
        for (unsigned int f = 0; f < mesh->mNumFaces; ++f) {
            const aiFace& face = mesh->mFaces[f];
            if (face.mNumIndices != 3) continue;  // points and lines carry no volume
            object.triangles.push_back(
                {static_cast<int>(face.mIndices[0]), static_cast<int>(face.mIndices[1]), static_cast<int>(face.mIndices[2])});
        }
        if (!object.triangles.empty()) out.push_back(std::move(object));
    }
    for (unsigned int c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], tf, out);
}
// No aiProcess_PreTransformVertices: it would merge objects that share a material.
constexpr unsigned int kImportFlags = aiProcess_Triangulate | aiProcess_JoinIdenticalVertices | aiProcess_SortByPType;

std::vector<Mesh> objectsOf(const Assimp::Importer& importer, const aiScene* scene, const std::string& where) {
    if (!scene || !scene->mRootNode || (scene->mFlags & AI_SCENE_FLAGS_INCOMPLETE))
        throw InputError(where, std::string("cannot read mesh: ") + importer.GetErrorString(),
                         "check that the file is a valid OBJ/STL/PLY/glTF mesh");
    std::vector<Mesh> objects;
    collect(scene, scene->mRootNode, aiMatrix4x4(), objects);
    if (objects.empty()) throw InputError(where, "mesh has no triangles", "export the part as a triangle mesh");
    return objects;
}
}  // namespace

bool isMeshFileExtension(const std::string& extension) {
    Assimp::Importer importer;
    std::string ext = extension;
    std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
    return !ext.empty() && importer.IsExtensionSupported(ext);
}

std::vector<Mesh> loadMeshObjects(const std::filesystem::path& file) {
    const std::string where = file.string();
    std::error_code ec;
    if (!std::filesystem::exists(file, ec))
        throw InputError(where, "mesh file does not exist", "check the path");
    if (!std::filesystem::is_regular_file(file, ec)) throw InputError(where, "is not a regular file");
    if (std::filesystem::file_size(file, ec) == 0)
        throw InputError(where, "mesh file is empty", "export the part again");
    Assimp::Importer importer;
    return objectsOf(importer, importer.ReadFile(where, kImportFlags), where);
}

std::vector<Mesh> loadMeshObjectsFromMemory(const std::string& data, const std::string& format,
                                            const std::string& where) {
    if (data.empty()) throw InputError(where, "mesh data is empty", "export the part again");
    Assimp::Importer importer;
    return objectsOf(importer, importer.ReadFileFromMemory(data.data(), data.size(), kImportFlags, format.c_str()),
                     where);
}

void writeObj(const std::vector<Mesh>& objects, const std::filesystem::path& file) {
    std::ostringstream out;
    out.precision(17);
    out << "# written by unbolt\n";
    std::size_t base = 1;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        out << "o piece_" << i << "\n";
        for (const auto& v : objects[i].vertices) out << "v " << v.x() << " " << v.y() << " " << v.z() << "\n";
        for (const auto& t : objects[i].triangles)
            out << "f " << t[0] + base << " " << t[1] + base << " " << t[2] + base << "\n";
        base += objects[i].vertices.size();
    }
    writeFileAtomic(file, out.str());
}

}  // namespace unbolt
