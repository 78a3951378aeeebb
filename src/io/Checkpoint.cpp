#include "io/Checkpoint.h"

#include "core/Error.h"
#include "io/H5.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <memory>
#include <utility>

namespace grit
{

namespace
{
void WriteReals(hid_t g, const std::string& name, const std::vector<Real>& v)
{
    h5::Write(g, name, v.data(), {hsize_t(v.size())});
}

// Bumped whenever what a checkpoint holds changes, so an old file is refused by name instead of
// failing on a size. 1: 11 reals per wall-contact result, no attribute; 2: 7 reals per wall-contact
// result; 3: the run's id (run_id), and the contact laws of docs/decisions/0001 (a state saved under
// the old laws must not continue under the new ones).
// Format 4: every dataset carries the Fletcher32 checksum (io/H5.h), and a checkpoint without it is
// refused.
constexpr long long kCheckpointFormat = 4;
constexpr int kResultReals = 7;    // force, torqueI, rollI (wall contacts)
constexpr int kGeometryReals = 10; // overlap, normal, point, velocity

void WriteContacts(hid_t loc, const std::string& name, const ContactList& c)
{
    h5::Handle g = h5::Group(loc, name);
    h5::SetAttr(g.Id(), "history_size", (long long)c.historySize);
    h5::SetAttr(g.Id(), "keep_geometry", (long long)(c.keepGeometry ? 1 : 0));
    h5::Write(g.Id(), "key", c.key.data(), {hsize_t(c.key.size())});
    WriteReals(g.Id(), "history", c.history);
    std::vector<Real> r;
    r.reserve(kResultReals * c.result.size());
    for (const auto& x : c.result)
    {
        for (const Vec3* v : {&x.force, &x.torqueI})
            r.insert(r.end(), {v->x(), v->y(), v->z()});
        r.push_back(x.rollI);
    }
    WriteReals(g.Id(), "result", r);
    h5::WriteVectors(g.Id(), "point", c.point);
    std::vector<Real> geo;
    std::vector<std::uint8_t> feature;
    for (const auto& x : c.geometry)
    {
        geo.push_back(x.overlap);
        for (const Vec3* v : {&x.normal, &x.point, &x.velocity})
            geo.insert(geo.end(), {v->x(), v->y(), v->z()});
        feature.push_back(x.feature);
    }
    WriteReals(g.Id(), "geometry", geo);
    h5::Write(g.Id(), "feature", feature.data(), {hsize_t(feature.size())});
    h5::Write(g.Id(), "present", c.present.data(), {hsize_t(c.present.size())});
    h5::Write(g.Id(), "touching", c.touching.data(), {hsize_t(c.touching.size())});
}

// A damaged or hand-edited checkpoint is refused on reading, by file, dataset and what was expected:
// the world trusts the lengths it restores, and a wrong one would read past an array.
void RequireLength(const std::string& path, const std::string& name, std::size_t got, std::size_t expected,
                   const char* what)
{
    Require(got == expected, "checkpoint '", path, "': ", name, " holds ", got, " entries, expected ",
            expected, " (", what, "); the file is damaged: run the case again without --resume");
}

template <typename V> void RequireFinite(const std::string& path, const std::string& name, const V& values)
{
    h5::RequireFinite("checkpoint '" + path + "'", name, values,
                      "; the file is damaged: run the case again without --resume");
}

ContactList ReadContacts(hid_t loc, const std::string& name, const std::string& path)
{
    h5::Handle g = h5::OpenGroup(loc, name);
    const std::string at = "/granular/" + name + "/";
    ContactList c;
    c.historySize = int(h5::GetAttrInt(g.Id(), "history_size"));
    c.keepGeometry = h5::GetAttrInt(g.Id(), "keep_geometry") != 0;
    Require(c.historySize >= 0, "checkpoint '", path, "': ", at, "history_size is negative");
    c.key = h5::ReadU64(g.Id(), "key");
    const std::size_t n = c.key.size();
    Require(std::is_sorted(c.key.begin(), c.key.end()), "checkpoint '", path, "': ", at,
            "key is not sorted; the file is damaged: run the case again without --resume");
    c.history = h5::ReadReal(g.Id(), "history");
    RequireLength(path, at + "history", c.history.size(), n * c.historySize, "history_size per key");
    RequireFinite(path, at + "history", c.history);
    // A sphere-pair list keeps no results (the world recomputes them; those out of touch are zero),
    // points, geometry or presence; a wall-contact list keeps one of each per key.
    const std::size_t kept = c.keepGeometry ? n : 0;
    const std::vector<Real> r = c.keepGeometry ? h5::ReadReal(g.Id(), "result") : std::vector<Real>();
    RequireLength(path, at + "result", r.size(), kResultReals * kept, "7 per wall contact");
    c.result.resize(kept);
    for (std::size_t k = 0; k < c.result.size(); ++k)
    {
        const Real* x = &r[kResultReals * k];
        c.result[k].force = Vec3(x[0], x[1], x[2]);
        c.result[k].torqueI = Vec3(x[3], x[4], x[5]);
        c.result[k].rollI = x[6];
    }
    c.point = h5::ReadVectors(g.Id(), "point");
    const std::vector<Real> geo = h5::ReadReal(g.Id(), "geometry");
    const std::vector<std::uint8_t> feature = h5::ReadU8(g.Id(), "feature");
    RequireLength(path, at + "point", c.point.size(), kept, "one per wall contact");
    RequireLength(path, at + "feature", feature.size(), kept, "one per wall contact");
    RequireLength(path, at + "geometry", geo.size(), kGeometryReals * kept, "10 per wall contact");
    c.geometry.resize(feature.size());
    for (std::size_t k = 0; k < feature.size(); ++k)
    {
        const Real* x = &geo[kGeometryReals * k];
        c.geometry[k].overlap = x[0];
        c.geometry[k].normal = Vec3(x[1], x[2], x[3]);
        c.geometry[k].point = Vec3(x[4], x[5], x[6]);
        c.geometry[k].velocity = Vec3(x[7], x[8], x[9]);
        c.geometry[k].feature = feature[k];
    }
    c.present = h5::ReadU8(g.Id(), "present");
    c.touching = h5::ReadU8(g.Id(), "touching");
    RequireFinite(path, at + "result", r);
    RequireFinite(path, at + "point", c.point);
    RequireFinite(path, at + "geometry", geo);
    RequireLength(path, at + "present", c.present.size(), kept, "one per wall contact");
    RequireLength(path, at + "touching", c.touching.size(), n, "one per key");
    return c;
}
} // namespace

void WriteCheckpoint(const std::string& path, const CheckpointData& d)
{
    const std::string tmp = path + ".tmp";
    h5::WriteWhole(path, tmp, "checkpoint",
                   [&](h5::File& f)
                   {
                       const hid_t root = f.Id();
                       h5::SetAttr(root, "scene", d.sceneText);
                       h5::SetAttr(root, "result", d.resultPath);
                       h5::SetAttr(root, "run_id", d.runId);
                       h5::SetAttr(root, "records", (long long)d.records);
                       h5::SetAttr(root, "wall_time_s", Real(d.wallSeconds));
                       h5::SetAttr(root, "format", kCheckpointFormat);
                       if (!d.bed.empty()) h5::SetAttr(root, "bed", d.bed);
                       const GranularWorld::Checkpoint& w = d.world;
                       h5::Handle g = h5::Group(root, "granular");
                       h5::SetAttr(g.Id(), "time", w.time);
                       h5::SetAttr(g.Id(), "step", (long long)w.step);
                       h5::SetAttr(g.Id(), "rebuilds", (long long)w.rebuilds);
                       h5::SetAttr(g.Id(), "steps_since_rebuild", (long long)w.stepsSinceRebuild);
                       h5::SetAttr(g.Id(), "wall_overflow", (long long)(w.wallOverflow ? 1 : 0));
                       h5::WriteVectors(g.Id(), "position", w.position);
                       h5::WriteQuaternions(g.Id(), "orientation", w.orientation);
                       h5::WriteVectors(g.Id(), "velocity", w.velocity);
                       h5::WriteVectors(g.Id(), "angular_momentum", w.angularMomentum);
                       h5::WriteVectors(g.Id(), "angular_velocity", w.angularVelocity);
                       h5::WriteVectors(g.Id(), "contact_velocity", w.contactVelocity);
                       h5::WriteVectors(g.Id(), "contact_angular_velocity", w.contactAngularVelocity);
                       h5::WriteVectors(g.Id(), "force", w.force);
                       h5::WriteVectors(g.Id(), "torque", w.torque);
                       h5::WriteVectors(g.Id(), "external_force", w.externalForce);
                       h5::WriteVectors(g.Id(), "reference", w.reference);
                       WriteReals(g.Id(), "rolling_moment", w.rollingMoment);
                       WriteReals(g.Id(), "wall_motion", w.wallMotion);
                       h5::Write(g.Id(), "wall_removed", w.wallRemoved.data(),
                                 {hsize_t(w.wallRemoved.size())});
                       h5::SetAttr(g.Id(), "force_rebuild", (long long)(w.forceRebuild ? 1 : 0));
                       h5::SetAttr(g.Id(), "max_speed_m_s", w.maxSpeed);
                       h5::SetAttr(g.Id(), "energy_start_J", w.energyStart);
                       h5::SetAttr(g.Id(), "energy_scale_J", w.energyScale);
                       WriteContacts(g.Id(), "pairs", w.pairs);
                       WriteContacts(g.Id(), "walls", w.walls);
                       // The active region's flags (ActiveRegion.h), when it is on; without them every clump
                       // resumes awake.
                       const ActiveRegion::State& a = w.active;
                       h5::SetAttr(g.Id(), "frozen_clump_steps", (long long)a.frozenClumpSteps);
                       h5::SetAttr(g.Id(), "clump_steps", (long long)a.clumpSteps);
                       if (!a.frozen.empty())
                       {
                           h5::Handle ga = h5::Group(g.Id(), "active");
                           const hsize_t n = a.frozen.size();
                           h5::Write(ga.Id(), "frozen", a.frozen.data(), {n});
                           h5::Write(ga.Id(), "wake", a.wake.data(), {n});
                           h5::Write(ga.Id(), "rest_steps", a.restCount.data(), {n});
                       }
                       WriteReals(root, "rigid", d.rigid);
                       WriteReals(root, "rig", d.rig);
                   });
}

CheckpointData ReadCheckpoint(const std::string& path)
{
    Require(std::filesystem::is_regular_file(path), "checkpoint '", path, "' does not exist");
    h5::File f(path, h5::Mode::ReadOnly);
    const hid_t root = f.Id();
    Require(h5::Exists(root, "granular"), "'", path, "' is not a grit checkpoint (no /granular group)");
    const long long format = h5::HasAttr(root, "format") ? h5::GetAttrInt(root, "format") : 1;
    Require(format == kCheckpointFormat, "checkpoint '", path, "' has format ", format,
            ", this grit reads format ", kCheckpointFormat, " (the file was written by ",
            format < kCheckpointFormat ? "an older" : "a newer",
            " grit): run the case again from the start, without --resume");
    const std::vector<std::string> bare = h5::Unchecksummed(root);
    Require(bare.empty(), "checkpoint '", path, "': dataset '", bare.empty() ? "" : bare[0],
            "' has no checksum, which every checkpoint of this format carries (the file was altered)");
    CheckpointData d;
    d.sceneText = h5::GetAttrString(root, "scene");
    d.resultPath = h5::GetAttrString(root, "result");
    d.runId = h5::GetAttrString(root, "run_id");
    d.records = std::size_t(h5::GetAttrInt(root, "records"));
    // Optional within format 2: checkpoints of running cases written before it was added still resume.
    d.wallSeconds = h5::HasAttr(root, "wall_time_s") ? h5::GetAttrReal(root, "wall_time_s") : -1.0;
    d.bed = h5::HasAttr(root, "bed") ? h5::GetAttrString(root, "bed") : std::string();
    h5::Handle g = h5::OpenGroup(root, "granular");
    GranularWorld::Checkpoint& w = d.world;
    w.time = h5::GetAttrReal(g.Id(), "time");
    w.step = std::uint64_t(h5::GetAttrInt(g.Id(), "step"));
    w.rebuilds = std::size_t(h5::GetAttrInt(g.Id(), "rebuilds"));
    w.stepsSinceRebuild = std::size_t(h5::GetAttrInt(g.Id(), "steps_since_rebuild"));
    w.wallOverflow = h5::GetAttrInt(g.Id(), "wall_overflow") != 0;
    w.maxSpeed = h5::GetAttrReal(g.Id(), "max_speed_m_s");
    w.energyStart = h5::GetAttrReal(g.Id(), "energy_start_J");
    w.energyScale = h5::GetAttrReal(g.Id(), "energy_scale_J");
    w.position = h5::ReadVectors(g.Id(), "position");
    w.orientation = h5::ReadQuaternions(g.Id(), "orientation");
    w.velocity = h5::ReadVectors(g.Id(), "velocity");
    w.angularMomentum = h5::ReadVectors(g.Id(), "angular_momentum");
    w.angularVelocity = h5::ReadVectors(g.Id(), "angular_velocity");
    w.contactVelocity = h5::ReadVectors(g.Id(), "contact_velocity");
    w.contactAngularVelocity = h5::ReadVectors(g.Id(), "contact_angular_velocity");
    w.force = h5::ReadVectors(g.Id(), "force");
    w.torque = h5::ReadVectors(g.Id(), "torque");
    w.externalForce = h5::ReadVectors(g.Id(), "external_force");
    w.reference = h5::ReadVectors(g.Id(), "reference");
    w.rollingMoment = h5::ReadReal(g.Id(), "rolling_moment");
    w.wallMotion = h5::ReadReal(g.Id(), "wall_motion");
    w.wallRemoved = h5::ReadU8(g.Id(), "wall_removed");
    w.forceRebuild = h5::GetAttrInt(g.Id(), "force_rebuild") != 0;
    w.pairs = ReadContacts(g.Id(), "pairs", path);
    w.walls = ReadContacts(g.Id(), "walls", path);
    if (h5::HasAttr(g.Id(), "clump_steps"))
    {
        w.active.frozenClumpSteps = std::uint64_t(h5::GetAttrInt(g.Id(), "frozen_clump_steps"));
        w.active.clumpSteps = std::uint64_t(h5::GetAttrInt(g.Id(), "clump_steps"));
    }
    if (h5::Exists(g.Id(), "active"))
    {
        h5::Handle ga = h5::OpenGroup(g.Id(), "active");
        w.active.frozen = h5::ReadU8(ga.Id(), "frozen");
        w.active.wake = h5::ReadU8(ga.Id(), "wake");
        w.active.restCount = h5::ReadU32(ga.Id(), "rest_steps");
        for (const char* name : {"frozen", "wake"})
            RequireLength(path, std::string("/granular/active/") + name,
                          name[0] == 'f' ? w.active.frozen.size() : w.active.wake.size(), w.position.size(),
                          "one per clump, as /granular/position");
        RequireLength(path, "/granular/active/rest_steps", w.active.restCount.size(), w.position.size(),
                      "one per clump, as /granular/position");
    }
    d.rigid = h5::ReadReal(root, "rigid");
    d.rig = h5::ReadReal(root, "rig");
    const std::size_t n = w.position.size();
    const std::pair<const char*, std::size_t> clumpArrays[] = {
        {"orientation", w.orientation.size()},
        {"velocity", w.velocity.size()},
        {"angular_momentum", w.angularMomentum.size()},
        {"angular_velocity", w.angularVelocity.size()},
        {"contact_velocity", w.contactVelocity.size()},
        {"contact_angular_velocity", w.contactAngularVelocity.size()},
        {"force", w.force.size()},
        {"torque", w.torque.size()},
        {"external_force", w.externalForce.size()},
        {"rolling_moment", w.rollingMoment.size()}};
    for (const auto& [name, size] : clumpArrays)
        RequireLength(path, std::string("/granular/") + name, size, n,
                      "one per clump, as /granular/position");
    RequireLength(path, "/granular/wall_removed", w.wallRemoved.size(), w.wallMotion.size(),
                  "one per wall, as /granular/wall_motion");
    RequireFinite(path, "/granular/position", w.position);
    RequireFinite(path, "/granular/orientation", w.orientation);
    RequireFinite(path, "/granular/velocity", w.velocity);
    RequireFinite(path, "/granular/angular_momentum", w.angularMomentum);
    RequireFinite(path, "/granular/angular_velocity", w.angularVelocity);
    RequireFinite(path, "/granular/contact_velocity", w.contactVelocity);
    RequireFinite(path, "/granular/contact_angular_velocity", w.contactAngularVelocity);
    RequireFinite(path, "/granular/force", w.force);
    RequireFinite(path, "/granular/torque", w.torque);
    RequireFinite(path, "/granular/external_force", w.externalForce);
    RequireFinite(path, "/granular/reference", w.reference);
    RequireFinite(path, "/granular/rolling_moment", w.rollingMoment);
    RequireFinite(path, "/granular/wall_motion", w.wallMotion);
    RequireFinite(path, "/rigid", d.rigid);
    RequireFinite(path, "/rig", d.rig);
    Require(std::isfinite(w.time), "checkpoint '", path, "': /granular time is not finite");
    return d;
}

} // namespace grit
