// A tet's measures a group at a time, cheapest first, for a search that can rule a position out
// at the first measure that decides it (the relaxation's candidate scoring). tetQuality is made
// of these steps, so every value read here is the bits tetQuality gives.
#pragma once

#include "vdbmesh/util/vec3.h"

#include <array>
#include <utility>

namespace vdbmesh::detail {

class TetSteps
{
public:
    /// The six edge lengths and the volume; `p` must outlive the steps.
    explicit TetSteps(const std::array<Vec3, 4>& p);

    double volume() const { return mVolume; }
    double edgeRatio() const;
    double scaledJacobian() const;

    /// The four face normals and the area, which shapeFactor, radiusRatio and dihedrals read.
    void measureNormals();
    double shapeFactor() const;
    double radiusRatio() const;
    /// The smallest and largest dihedral angle, in degrees.
    std::pair<double, double> dihedrals() const;

    /// The smallest and largest face angle, in degrees (twelve corner cosines and two acos: the
    /// dearest step, hence last).
    std::pair<double, double> faceAngles() const;

private:
    double circumradius() const;

    const std::array<Vec3, 4>& mP;
    double mLength[4][4];
    Vec3 mA, mB, mC;
    double mDet, mVolume;
    std::array<Vec3, 4> mNormal{};
    std::array<double, 4> mNormalLength{};
    double mArea = 0;
};

}  // namespace vdbmesh::detail
