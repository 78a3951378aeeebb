// The public API's free functions: version, mesh files, whole-scene runs.
#include "grit/Mesh.h"
#include "grit/Run.h"
#include "grit/Version.h"

#include "ApiConvert.h"
#include "ApiGuard.h"
#include "app/Runner.h"
#include "core/Error.h"
#include "rigid/MeshImport.h"

namespace grit
{

const char* LibraryVersion()
{
    return GRIT_VERSION_STRING;
}

Mesh ReadMesh(const std::string& path, double scale)
{
    return Guard(
        [&]
        {
            Require(scale > 0, "grit::ReadMesh: ", path, ": scale must be > 0, got ", scale);
            MeshTransform t;
            t.scale = Vec3::Constant(scale);
            const TriangleMesh m = LoadMesh(path, t);
            Mesh out;
            for (const Vec3& v : m.vertices)
                out.vertices.push_back(Out(v));
            out.triangles = m.triangles;
            return out;
        });
}

RunReport RunScene(const RunRequest& request)
{
    return Guard(
        [&]
        {
            RunOptions o;
            o.scene = request.scene;
            o.overrides = request.overrides;
            o.outDir = request.outDir;
            o.threads = request.threads;
            o.force = request.replace;
            o.resume = request.resume;
            o.progress = false;
            const RunOutcome r = grit::RunScene(o);
            RunReport report;
            report.exitCode = r.exitCode;
            report.resultPath = r.resultPath;
            report.steps = r.steps;
            report.wallSeconds = r.wallSeconds;
            report.stateHash = r.stateHash;
            return report;
        });
}

} // namespace grit
