#pragma once
// Mesh files through assimp (any format it reads: OBJ, STL, PLY, glTF, ...), and OBJ export.
#include <filesystem>
#include <vector>

#include "core/Mesh.h"

namespace unbolt {

/// Reads every mesh of a file, node transforms applied, one entry per object of the file (OBJ objects
/// and groups stay separate, so a file can carry its own convex pieces). Identical vertices are joined.
/// Throws InputError naming the file when it is missing, unreadable or holds no triangles.
std::vector<Mesh> loadMeshObjects(const std::filesystem::path& file);

/// The same from bytes in memory: `format` is the file extension without dot ("obj", "stl", ...), `where`
/// names the source in errors. Files referenced by the data (OBJ material libraries) are not read.
std::vector<Mesh> loadMeshObjectsFromMemory(const std::string& data, const std::string& format,
                                            const std::string& where);

/// Writes objects to an OBJ file (one `o` block each), atomically.
void writeObj(const std::vector<Mesh>& objects, const std::filesystem::path& file);

/// File extensions (lower case, with dot) that assimp can import on this build.
bool isMeshFileExtension(const std::string& extension);

}  // namespace unbolt
