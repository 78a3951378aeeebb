#include "rigid/MeshMass.h"

#include "core/Error.h"

namespace grit
{

MeshMass ComputeMeshMass(const TriangleMesh& mesh, const std::string& source)
{
    // Per tetrahedron (0, a, b, c) of signed volume V = a.(b x c)/6: the first moment is V (a+b+c)/4
    // and the second moments integral x_i x_j dV = V/20 (sum_k p_k,i p_k,j + s_i s_j), s = a + b + c.
    Real volume = 0;
    Vec3 first = Vec3::Zero();
    Mat3 second = Mat3::Zero(); // integral of x x^T over the solid
    for (const auto& t : mesh.triangles)
    {
        const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
        const Real v = a.dot(b.cross(c)) / 6.0;
        const Vec3 s = a + b + c;
        volume += v;
        first += v * s / 4.0;
        second += v / 20.0 * (a * a.transpose() + b * b.transpose() + c * c.transpose() + s * s.transpose());
    }
    Require(volume > 0, source, ": the mesh encloses no volume (", volume,
            " m^3): it must be closed with triangles wound counter-clockwise seen from outside");
    MeshMass m;
    m.volume = volume;
    m.centerOfMass = first / volume;
    // Inertia about the origin from the second moments, I = tr(S) 1 - S, then moved to the COM
    // (parallel axis theorem, per unit density).
    const Mat3 originInertia = second.trace() * Mat3::Identity() - second;
    const Vec3& c = m.centerOfMass;
    m.inertiaAtCom = originInertia - volume * (c.squaredNorm() * Mat3::Identity() - c * c.transpose());
    return m;
}

} // namespace grit
