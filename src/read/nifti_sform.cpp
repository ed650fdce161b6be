#include "read/nifti_sform.h"

#include "vdbmesh/util/errors.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

namespace vdbmesh::detail {

namespace {

using Matrix = std::array<std::array<double, 3>, 3>;

Matrix
inverseTransposed(const Matrix& m)
{
    // The cofactor matrix over the determinant is the inverse transposed.
    Matrix c{};
    for (int r = 0; r < 3; ++r) {
        for (int k = 0; k < 3; ++k) {
            const int r1 = (r + 1) % 3, r2 = (r + 2) % 3, k1 = (k + 1) % 3, k2 = (k + 2) % 3;
            c[r][k] = m[r1][k1] * m[r2][k2] - m[r1][k2] * m[r2][k1];
        }
    }
    const double det = m[0][0] * c[0][0] + m[0][1] * c[0][1] + m[0][2] * c[0][2];
    for (auto& row : c) {
        for (double& v : row) v /= det;
    }
    return c;
}

// The orthogonal polar factor by Newton's iteration X <- (X + X^-T) / 2, which converges
// quadratically from a matrix this close to orthogonal (the caller has checked it is).
Matrix
polarFactor(Matrix x)
{
    for (int iteration = 0; iteration < 20; ++iteration) {
        const Matrix y = inverseTransposed(x);
        double change = 0;
        for (int r = 0; r < 3; ++r) {
            for (int c = 0; c < 3; ++c) {
                const double next = 0.5 * (x[r][c] + y[r][c]);
                change = std::max(change, std::abs(next - x[r][c]));
                x[r][c] = next;
            }
        }
        if (change < 1e-15) break;
    }
    return x;
}

std::string
triple(const std::array<double, 3>& v)
{
    std::ostringstream s;
    s << v[0] << " x " << v[1] << " x " << v[2];
    return s.str();
}

}  // namespace

bool
isOrientationRefusal(const std::string& itkReason)
{
    return itkReason.find("orthonormal direction cosines") != std::string::npos;
}

SformGeometry
sformGeometry(const std::string& path, const NiftiLayout& layout)
{
    if (layout.sformCode <= 0) {
        throw InputError(
            path + ": ITK refuses its orientation and it has no sform to read instead");
    }
    // Columns of the sform are the RAS steps of the voxel axes (readNiftiLayout has checked
    // they are finite and not zero).
    Matrix unit{};
    std::array<double, 3> spacing{};
    for (int c = 0; c < 3; ++c) {
        double norm2 = 0;
        for (int r = 0; r < 3; ++r)
            norm2 += double(layout.srow[4 * r + c]) * layout.srow[4 * r + c];
        spacing[c] = std::sqrt(norm2);
        for (int r = 0; r < 3; ++r) unit[r][c] = layout.srow[4 * r + c] / spacing[c];
    }
    double deviation = 0;
    for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
            double dot = 0;
            for (int r = 0; r < 3; ++r) dot += unit[r][a] * unit[r][b];
            deviation = std::max(deviation, std::abs(dot - (a == b ? 1.0 : 0.0)));
        }
    }
    if (!(deviation <= kSformOrthonormalTolerance)) {
        std::ostringstream m;
        m << path << ": the sform's axes are not orthonormal (largest |R^T R - I| is " << deviation
          << ", more than " << kSformOrthonormalTolerance
          << "): a sheared or skewed voxel grid cannot be meshed as it is; resample it first";
        throw InputError(m.str());
    }
    const Matrix rotation = polarFactor(unit);
    SformGeometry out;
    out.deviation = deviation;
    // NIfTI's world is RAS, ITK's LPS: the first two world coordinates change sign.
    const double flip[3] = {-1, -1, 1};
    for (int r = 0; r < 3; ++r) {
        out.geometry.origin[r] = flip[r] * double(layout.srow[4 * r + 3]);
        for (int c = 0; c < 3; ++c) out.geometry.direction[3 * r + c] = flip[r] * rotation[r][c];
    }
    out.geometry.spacing = spacing;
    std::ostringstream note;
    note << "orientation from the sform (sform_code " << layout.sformCode
         << "; ITK 5.2 refuses it), orthonormalised from a deviation of " << deviation;
    bool pixdimAgrees = true;
    std::array<double, 3> pixdim{};
    for (int a = 0; a < 3; ++a) {
        pixdim[a] = layout.pixdim[a];
        pixdimAgrees = pixdimAgrees && std::abs(pixdim[a] - spacing[a]) <= 1e-4 * spacing[a];
    }
    if (!pixdimAgrees) {
        note << "; pixdim " << triple(pixdim) << " mm disagrees with the sform's spacing "
             << triple(spacing) << " mm, which is used";
    }
    out.note = note.str();
    return out;
}

}  // namespace vdbmesh::detail
