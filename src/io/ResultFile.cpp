#include "io/ResultFile.h"

#include "core/Error.h"
#include "io/Units.h"

#include <cstdio>
#include <filesystem>
#include <fstream>

#ifndef GRIT_VERSION_TEXT
#define GRIT_VERSION_TEXT "unknown"
#endif
#include "GritCommit.h" // GRIT_GIT_COMMIT, written at every build (src/io/CommitId.cmake)

namespace grit
{

std::string GritVersion()
{
    return GRIT_VERSION_TEXT;
}
std::string GritCommit()
{
    return GRIT_GIT_COMMIT;
}

namespace
{
std::string XdmfPathFor(const std::string& h5)
{
    std::filesystem::path p(h5);
    p.replace_extension(".xmf");
    return p.string();
}

std::string SnapshotName(std::size_t n)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "/snapshots/%06zu", n);
    return buf;
}

} // namespace

ResultFile::ResultFile(const std::string& path, const std::vector<std::string>& columns, const RunInfo& info)
    : mXdmfPath(XdmfPathFor(path)), mColumns(columns)
{
    mFile = std::make_unique<h5::File>(path, h5::Mode::Create);
    try
    {
        mFile->Reserve(2 * (info.sceneText.size() + info.sceneFile.size()) + columns.size() * 16384 + 262144);
        WriteHeader(columns, info);
    }
    catch (const WriteFailure&)
    {
        // Nothing of the run is in it yet: no stub is left behind.
        mFile->Abandon();
        std::error_code ec;
        std::filesystem::remove(path, ec);
        throw;
    }
}

void ResultFile::WriteHeader(const std::vector<std::string>& columns, const RunInfo& info)
{
    const hid_t root = mFile->Id();
    h5::SetAttr(root, "scene_file", info.sceneFile);
    h5::SetAttr(root, "run_id", info.runId);
    h5::SetAttr(root, "scene", info.sceneText);
    h5::SetAttr(root, "grit_version", GritVersion());
    h5::SetAttr(root, "git_commit", GritCommit());
    h5::SetAttr(root, "threads", (long long)info.threads);
    h5::SetAttr(root, "time_step_s", info.timeStep);
    h5::SetAttr(root, "rayleigh_fraction", info.rayleighFraction);
    if (!info.bed.empty())
    {
        h5::SetAttr(root, "bed", info.bed);
        h5::SetAttr(root, "bed_builder", (long long)info.bedBuilder);
        h5::SetAttr(root, "bed_slope_x", info.bedSlopeX);
        h5::SetAttr(root, "bed_slope_y", info.bedSlopeY);
    }
    h5::SetAttr(root, "status", std::string("running"));
    h5::SetAttr(root, "format_version", kResultFormat);
    h5::Handle ts = h5::Group(root, "timeseries");
    std::string names;
    for (const auto& c : columns)
    {
        h5::CreateAppendable(ts.Id(), c, 1024);
        h5::SetAttrOn(ts.Id(), c, "units", ColumnUnit(c));
        if (const std::string d = ColumnDescription(c); !d.empty())
            h5::SetAttrOn(ts.Id(), c, "description", d);
        names += (names.empty() ? "" : ",") + c;
    }
    h5::SetAttr(ts.Id(), "columns", names);
    h5::Group(root, "snapshots");
    mFile->Flush();
}

ResultFile::ResultFile(const std::string& path, const std::vector<std::string>& columns, std::size_t records,
                       std::uint64_t step)
    : mXdmfPath(XdmfPathFor(path)), mColumns(columns), mRecords(records)
{
    mFile = std::make_unique<h5::File>(path, h5::Mode::ReadWrite);
    mFile->Reserve(columns.size() * 16384 + (1 << 20));
    const hid_t root = mFile->Id();
    h5::Handle ts = h5::OpenGroup(root, "timeseries");
    for (const auto& c : columns)
    {
        Require(h5::Exists(ts.Id(), c), "result '", path, "': no timeseries column '", c,
                "' (written by another scene, or by a grit from before that column: run the case again "
                "from the start, without --resume)");
        Require(h5::Length(ts.Id(), c) >= records, "result '", path, "': column '", c,
                "' has fewer than the ", records, " records the checkpoint expects");
        h5::Truncate(ts.Id(), c, records);
    }
    // Keep the snapshots up to the checkpoint; rebuild the list the XDMF file is written from.
    for (std::size_t n = 0;; ++n)
    {
        const std::string name = SnapshotName(n);
        if (!h5::Exists(root, name)) break;
        h5::Handle g = h5::OpenGroup(root, name);
        const std::uint64_t s = std::uint64_t(h5::GetAttrInt(g.Id(), "step"));
        if (s > step)
        {
            g.Reset();
            for (std::size_t m = n;; ++m)
            {
                if (!h5::Exists(root, SnapshotName(m))) break;
                h5::Delete(root, SnapshotName(m));
            }
            break;
        }
        SnapshotInfo info;
        info.step = s;
        info.time = h5::GetAttrReal(g.Id(), "time");
        info.clumps = std::size_t(h5::GetAttrInt(g.Id(), "clumps"));
        info.spheres = std::size_t(h5::GetAttrInt(g.Id(), "spheres"));
        if (h5::Exists(g.Id(), "meshes"))
        {
            const std::string list = h5::GetAttrString(g.Id(), "mesh_names");
            std::size_t pos = 0;
            while (pos < list.size())
            {
                const std::size_t comma = list.find(',', pos);
                const std::string mesh = list.substr(pos, comma - pos);
                const std::size_t tris = h5::ReadU32(root, "/meshes/" + mesh + "/triangles").size() / 3;
                const std::size_t verts = h5::ReadReal(g.Id(), "meshes/" + mesh + "/vertices").size() / 3;
                info.meshes.emplace_back(mesh, tris);
                info.vertices.push_back(verts);
                if (comma == std::string::npos) break;
                pos = comma + 1;
            }
        }
        mSnapshots.push_back(info);
    }
    h5::SetAttr(root, "status", std::string("running"));
    WriteXdmf();
    mFile->Flush();
}

void ResultFile::Add(const std::vector<Real>& row)
{
    Require(row.size() == mColumns.size(), "result: row of ", row.size(), " values for ", mColumns.size(),
            " columns");
    mBuffer.push_back(row);
    if (mBuffer.size() >= mFlushEvery) Flush();
}

template <typename F> void ResultFile::Guarded(F&& write)
{
    try
    {
        write();
    }
    catch (const WriteFailure&)
    {
        // A write HDF5 began and could not finish: the file holds what the last flush left, plus
        // parts of this update; closing it would add more, so it is left as it is.
        if (!mFile->Abandoned()) mFile->Abandon();
        throw;
    }
}

void ResultFile::Flush()
{
    // Raw rows twice over (chunks and their B-tree), a new chunk per column, metadata.
    mFile->Reserve(mBuffer.size() * mColumns.size() * 16 + mColumns.size() * 16384 + 65536);
    Guarded([&] { FlushRows(); });
}

void ResultFile::FlushRows()
{
    if (!mBuffer.empty())
    {
        h5::Handle ts = h5::OpenGroup(mFile->Id(), "timeseries");
        std::vector<Real> column(mBuffer.size());
        for (std::size_t c = 0; c < mColumns.size(); ++c)
        {
            for (std::size_t r = 0; r < mBuffer.size(); ++r)
                column[r] = mBuffer[r][c];
            h5::Append(ts.Id(), mColumns[c], column);
        }
        mRecords += mBuffer.size();
        mBuffer.clear();
    }
    mFile->Flush();
}

void ResultFile::Snapshot(std::uint64_t step, Real time, const ParticleStore& p,
                          const std::vector<PlacedMesh>& meshes)
{
    // Raw data, plus a group and about fifteen datasets' headers and chunk indexes.
    std::uint64_t bytes = p.ClumpCount() * (13 * 8 + 12) + p.SphereCount() * 36 + 131072;
    for (const auto& m : meshes)
        bytes += m.mesh->vertices.size() * 24 + m.mesh->triangles.size() * 12;
    mFile->Reserve(bytes + bytes / 4);
    Guarded([&] { WriteSnapshot(step, time, p, meshes); });
    Flush();
}

void ResultFile::WriteSnapshot(std::uint64_t step, Real time, const ParticleStore& p,
                               const std::vector<PlacedMesh>& meshes)
{
    const hid_t root = mFile->Id();
    const std::string name = SnapshotName(mSnapshots.size());
    h5::Handle g = h5::Group(root, name);
    const hsize_t n = p.ClumpCount(), ns = p.SphereCount();
    h5::SetAttr(g.Id(), "step", (long long)step);
    h5::SetAttr(g.Id(), "time", time);
    h5::SetAttr(g.Id(), "clumps", (long long)n);
    h5::SetAttr(g.Id(), "spheres", (long long)ns);
    h5::WriteVectors(g.Id(), "position", p.position);
    h5::WriteVectors(g.Id(), "velocity", p.velocity);
    h5::WriteVectors(g.Id(), "angular_velocity", p.angularVelocity);
    h5::WriteQuaternions(g.Id(), "orientation", p.orientation);
    std::vector<std::uint32_t> tpl(p.templateId.begin(), p.templateId.end());
    h5::Write(g.Id(), "template", tpl.data(), {n});
    h5::Write(g.Id(), "id", p.id.data(), {n});
    h5::WriteVectors(g.Id(), "sphere_position", p.spherePosition);
    h5::Write(g.Id(), "sphere_radius", p.sphereRadius.data(), {ns});
    h5::Write(g.Id(), "sphere_owner", p.sphereOwner.data(), {ns});
    for (const char* d : {"position", "velocity", "angular_velocity", "orientation", "template", "id",
                          "sphere_position", "sphere_radius", "sphere_owner"})
        h5::SetAttrOn(g.Id(), d, "units", DatasetUnit(d));
    SnapshotInfo info{step, time, n, ns, {}, {}};
    std::string names;
    for (const auto& m : meshes)
    {
        const std::string tris = "/meshes/" + m.name + "/triangles";
        if (!h5::Exists(root, tris))
        {
            h5::Handle mg = h5::Group(root, "/meshes/" + m.name);
            std::vector<std::uint32_t> t;
            for (const auto& f : m.mesh->triangles)
                t.insert(t.end(), f.begin(), f.end());
            h5::Write(mg.Id(), "triangles", t.data(), {hsize_t(m.mesh->triangles.size()), 3});
            h5::SetAttrOn(mg.Id(), "triangles", "units", DatasetUnit("triangles"));
        }
        std::vector<Vec3> world;
        const Mat3 R = m.orientation.toRotationMatrix();
        for (const auto& v : m.mesh->vertices)
            world.push_back(m.position + R * v);
        h5::Handle mg = h5::Group(g.Id(), "meshes/" + m.name);
        h5::WriteVectors(mg.Id(), "vertices", world);
        h5::SetAttrOn(mg.Id(), "vertices", "units", DatasetUnit("vertices"));
        info.meshes.emplace_back(m.name, m.mesh->triangles.size());
        info.vertices.push_back(world.size());
        names += (names.empty() ? "" : ",") + m.name;
    }
    if (!meshes.empty()) h5::SetAttr(g.Id(), "mesh_names", names);
    mSnapshots.push_back(info);
    WriteXdmf();
}

void ResultFile::Summary(const std::string& window, const SummaryWindow& w,
                         const std::vector<SummaryEntry>& entries,
                         const std::vector<std::pair<std::string, Real>>& attributes)
{
    mFile->Reserve(65536 + entries.size() * 4096 + attributes.size() * 512);
    Guarded([&] { WriteSummary(window, w, entries, attributes); });
    Flush();
}

void ResultFile::WriteSummary(const std::string& window, const SummaryWindow& w,
                              const std::vector<SummaryEntry>& entries,
                              const std::vector<std::pair<std::string, Real>>& attributes)
{
    const hid_t root = mFile->Id();
    if (h5::Exists(root, "summary")) h5::Delete(root, "summary");
    h5::Handle g = h5::Group(root, "summary");
    h5::SetAttr(g.Id(), "window", window);
    h5::SetAttr(g.Id(), "window_by", w.by);
    h5::SetAttr(g.Id(), "window_lo", w.lo);
    h5::SetAttr(g.Id(), "window_hi", w.hi);
    h5::SetAttr(g.Id(), "window_unit", w.unit);
    for (const auto& [name, value] : attributes)
        h5::SetAttr(g.Id(), name, value);
    for (const auto& e : entries)
    {
        h5::Handle q = h5::Group(g.Id(), e.quantity);
        h5::SetAttr(q.Id(), "mean", e.mean);
        h5::SetAttr(q.Id(), "std", e.std);
        h5::SetAttr(q.Id(), "sem", e.sem);
        h5::SetAttr(q.Id(), "samples", (long long)e.samples);
        h5::SetAttr(q.Id(), "units", ColumnUnit(e.quantity));
    }
}

void ResultFile::SetAttribute(const std::string& name, const std::string& value)
{
    mFile->Reserve(2 * value.size() + 16384);
    Guarded([&] { h5::SetAttr(mFile->Id(), name, value); });
}

void ResultFile::SetAttribute(const std::string& name, Real value)
{
    mFile->Reserve(16384);
    Guarded([&] { h5::SetAttr(mFile->Id(), name, value); });
}

bool ResultFile::SetFinalStatus(const std::string& status)
{
    if (mFile->Abandoned()) return false;
    try
    {
        // The room a failed reservation left: every reservation keeps kTailBytes past its write.
        mFile->Reserve(0);
        Guarded(
            [&]
            {
                h5::SetAttr(mFile->Id(), "status", status);
                mFile->Flush();
            });
        return true;
    }
    catch (const WriteFailure&)
    {
        return false;
    }
}

void ResultFile::WriteXdmf() const
{
    // Written to a temporary and renamed, so ParaView never reads half a file.
    const std::string h5name = std::filesystem::path(mFile->Path()).filename().string();
    const std::string tmp = mXdmfPath + ".tmp";
    {
        std::ofstream x(tmp);
        x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
          << "<Grid Name=\"grit\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        auto item = [&](const std::string& dims, const char* type, int precision, const std::string& path)
        {
            x << "<DataItem Dimensions=\"" << dims << "\" NumberType=\"" << type << "\" Precision=\""
              << precision << "\" Format=\"HDF\">" << h5name << ":" << path << "</DataItem>";
        };
        for (std::size_t k = 0; k < mSnapshots.size(); ++k)
        {
            const SnapshotInfo& s = mSnapshots[k];
            const std::string g = SnapshotName(k);
            x << "<Grid Name=\"step " << s.step << "\" GridType=\"Collection\" CollectionType=\"Spatial\">\n"
              << "<Time Value=\"" << s.time << "\"/>\n";
            x << "<Grid Name=\"spheres\" GridType=\"Uniform\">\n<Topology TopologyType=\"Polyvertex\" "
              << "NumberOfElements=\"" << s.spheres << "\"/>\n<Geometry GeometryType=\"XYZ\">";
            item(std::to_string(s.spheres) + " 3", "Float", 8, g + "/sphere_position");
            x << "</Geometry>\n<Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">";
            item(std::to_string(s.spheres), "Float", 8, g + "/sphere_radius");
            x << "</Attribute>\n<Attribute Name=\"clump\" AttributeType=\"Scalar\" Center=\"Node\">";
            item(std::to_string(s.spheres), "UInt", 4, g + "/sphere_owner");
            x << "</Attribute>\n</Grid>\n";
            for (std::size_t m = 0; m < s.meshes.size(); ++m)
            {
                const auto& [name, tris] = s.meshes[m];
                x << "<Grid Name=\"" << name
                  << "\" GridType=\"Uniform\">\n<Topology TopologyType=\"Triangle\" "
                  << "NumberOfElements=\"" << tris << "\">";
                item(std::to_string(tris) + " 3", "UInt", 4, "/meshes/" + name + "/triangles");
                x << "</Topology>\n<Geometry GeometryType=\"XYZ\">";
                item(std::to_string(s.vertices[m]) + " 3", "Float", 8, g + "/meshes/" + name + "/vertices");
                x << "</Geometry>\n</Grid>\n";
            }
            x << "</Grid>\n";
        }
        x << "</Grid>\n</Domain>\n</Xdmf>\n";
        x.flush();
        if (!x)
        {
            std::error_code ec;
            std::filesystem::remove(tmp, ec);
            FailWrite("cannot write '", tmp, "' (the disk is full?); '", mXdmfPath,
                      "' keeps its last version");
        }
    }
    std::filesystem::rename(tmp, mXdmfPath);
}

} // namespace grit
