// Fuzz target: a mesh file's bytes (format UNBOLT_FUZZ_FORMAT: obj or stl, text or binary) through the
// loader and everything a part goes through before decomposition: finite and index checks, welding,
// the watertight check, connected components and the convexity test of each.
// Bad input must end in InputError; any other exception, crash or sanitizer report is a finding.
#include <cstdint>
#include <string>

#include "core/Errors.h"
#include "core/Mesh.h"
#include "core/MeshIO.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string bytes(reinterpret_cast<const char*>(data), size);
    try {
        for (const unbolt::Mesh& raw : unbolt::loadMeshObjectsFromMemory(bytes, UNBOLT_FUZZ_FORMAT, "fuzz")) {
            const unbolt::Mesh object = unbolt::prepareMeshObject(raw, "fuzz");
            const double slack = 1e-5 * object.bounds().largestExtent();
            for (const unbolt::Mesh& component : unbolt::connectedComponents(object))
                (void)unbolt::isConvex(component, slack);
            (void)object.signedVolume();
        }
    } catch (const unbolt::InputError&) {
    }
    return 0;
}
