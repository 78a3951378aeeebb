#include "io/BedFile.h"

#include "core/Error.h"
#include "core/Hash.h"
#include "io/H5.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <unistd.h>

namespace grit
{

void SaveBed(const std::string& path, const SavedBed& b)
{
    // The temporary's name is the process's own: two runs that find the bed missing at once (a
    // study's parallel steps) both build it, identically, and each renames its own complete file.
    const std::string tmp = path + ".tmp" + std::to_string(::getpid());
    h5::WriteWhole(path, tmp, "bed",
                   [&](h5::File& f)
                   {
                       h5::SetAttr(f.Id(), "checksums", std::string("fletcher32"));
                       h5::Handle g = h5::Group(f.Id(), "bed");
                       const hsize_t n = b.position.size();
                       h5::WriteVectors(g.Id(), "position", b.position);
                       h5::WriteVectors(g.Id(), "velocity", b.velocity);
                       h5::WriteVectors(g.Id(), "angular_velocity", b.angularVelocity);
                       h5::WriteQuaternions(g.Id(), "orientation", b.orientation);
                       h5::Write(g.Id(), "template", b.templateId.data(), {n});
                       h5::Write(g.Id(), "scale", b.scale.data(), {n});
                       h5::SetAttr(g.Id(), "section", b.section);
                       h5::SetAttr(g.Id(), "material", b.material);
                       h5::SetAttr(g.Id(), "surface_height_m", b.surface);
                       h5::SetAttr(g.Id(), "flatness_rms_m", b.flatness);
                       h5::SetAttr(g.Id(), "slope_x", b.slopeX);
                       h5::SetAttr(g.Id(), "slope_y", b.slopeY);
                       h5::SetAttr(g.Id(), "builder", (long long)b.builder);
                       h5::SetAttr(g.Id(), "bulk_density_kg_m3", b.bulkDensity);
                       h5::SetAttr(g.Id(), "kinetic_energy_J", b.kineticEnergy);
                       h5::SetAttr(g.Id(), "settled", (long long)(b.settled ? 1 : 0));
                       h5::SetAttr(g.Id(), "count", (long long)n);
                   });
}

std::string BedFingerprint(const SavedBed& b)
{
    Hasher h;
    h.Add(&b.builder, sizeof b.builder);
    h.AddVector(b.position);
    h.AddVector(b.orientation);
    h.AddVector(b.templateId);
    h.AddVector(b.scale);
    h.Add(&b.surface, sizeof b.surface);
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", (unsigned long long)h.Value());
    return hex;
}

SavedBed LoadBed(const std::string& path)
{
    Require(std::filesystem::is_regular_file(path), "bed file '", path, "' does not exist");
    h5::File f(path, h5::Mode::ReadOnly);
    Require(h5::Exists(f.Id(), "bed"), "bed file '", path, "' holds no /bed group");
    // Beds saved with checksums say so; one that says so and has a dataset without is refused. (Beds
    // saved before grit wrote checksums are still read.)
    if (h5::HasAttr(f.Id(), "checksums"))
    {
        const std::vector<std::string> bare = h5::Unchecksummed(f.Id());
        Require(bare.empty(), "bed file '", path, "': dataset '", bare.empty() ? "" : bare[0],
                "' has no checksum, which the file says its datasets carry (the file was altered)");
    }
    h5::Handle g = h5::OpenGroup(f.Id(), "bed");
    SavedBed b;
    b.position = h5::ReadVectors(g.Id(), "position");
    b.velocity = h5::ReadVectors(g.Id(), "velocity");
    b.angularVelocity = h5::ReadVectors(g.Id(), "angular_velocity");
    b.orientation = h5::ReadQuaternions(g.Id(), "orientation");
    b.templateId = h5::ReadU32(g.Id(), "template");
    b.scale = h5::ReadReal(g.Id(), "scale");
    const std::size_t n = b.position.size();
    Require(b.velocity.size() == n && b.angularVelocity.size() == n && b.orientation.size() == n &&
                b.templateId.size() == n && b.scale.size() == n,
            "bed file '", path, "': datasets under /bed differ in length");
    // A damaged or hand-edited file is refused here, naming its row, rather than deep in the world
    // whose message could not say which file the clump came from.
    const std::string subject = "bed file '" + path + "'";
    h5::RequireFinite(subject, "/bed/position", b.position, "");
    h5::RequireFinite(subject, "/bed/velocity", b.velocity, "");
    h5::RequireFinite(subject, "/bed/angular_velocity", b.angularVelocity, "");
    h5::RequireFinite(subject, "/bed/orientation", b.orientation, "");
    for (std::size_t c = 0; c < n; ++c)
        Require(std::isfinite(b.scale[c]) && b.scale[c] > 0, subject, ": /bed/scale row ", c,
                " is not a positive number (", b.scale[c], ")");
    b.section = h5::GetAttrString(g.Id(), "section");
    b.material = h5::GetAttrString(g.Id(), "material");
    b.surface = h5::GetAttrReal(g.Id(), "surface_height_m");
    b.flatness = h5::GetAttrReal(g.Id(), "flatness_rms_m");
    // Beds saved before the builder was recorded have none of these three: builder 0.
    b.builder = h5::HasAttr(g.Id(), "builder") ? int(h5::GetAttrInt(g.Id(), "builder")) : 0;
    if (b.builder > 0)
    {
        b.slopeX = h5::GetAttrReal(g.Id(), "slope_x");
        b.slopeY = h5::GetAttrReal(g.Id(), "slope_y");
    }
    b.bulkDensity = h5::GetAttrReal(g.Id(), "bulk_density_kg_m3");
    b.kineticEnergy = h5::GetAttrReal(g.Id(), "kinetic_energy_J");
    b.settled = h5::GetAttrInt(g.Id(), "settled") != 0;
    return b;
}

} // namespace grit
