/// @file nifti_sform.h
/// @brief A NIfTI-1 file's geometry from its sform, as nibabel reads it, for the headers
/// ITK 5.2 refuses although their sform is a rotation.
///
/// Why ITK refuses them: with qform_code 0 ITK's NiftiImageIO takes the sform only when its
/// IsAffine() accepts it, and ITK 5.2 decides that in single precision: it inverts the 4x4
/// sform by SVD in float and compares the translation of that inverse with the one of the
/// 3x3 inverse within 0.01 mm. A rotated sform with an offset of hundreds of millimetres (a
/// VerSe label map: P-I-R turned 4.6 degrees, offset -808 mm) differs by 0.02 mm in float
/// alone, so the sform is called "not affine", no qform is left, and the file is refused with
/// "ITK only supports orthonormal direction cosines". In double precision the two inverses
/// agree to 1e-11 mm. An axis-aligned sform inverts exactly in float and is read.
#pragma once

#include "read/nifti_raw_check.h"

#include "vdbmesh/read/scan_geometry.h"

#include <string>

namespace vdbmesh::detail {

/// @brief How far the sform's normalised columns may be from orthonormal (the largest entry
/// of |R^T R - I|) and still be read as a rotation: ITK's own test of a direction matrix. The
/// polar factor used instead moves a point at most about half this times its distance from
/// the origin voxel, in voxels: 0.05 voxel across a 1000-voxel scan.
constexpr double kSformOrthonormalTolerance = 1e-4;

/// @brief The geometry of an sform, in ITK's convention (LPS) and precision.
struct SformGeometry
{
    ScanGeometry geometry;
    double deviation = 0;  ///< largest entry of |R^T R - I| before orthonormalising
    std::string note;      ///< for `info` and the records: what was read and what was changed
};

/// @brief True when ITK's reason for refusing a NIfTI header is its orientation alone.
bool isOrientationRefusal(const std::string& itkReason);

/// @brief The sform of `layout` as nibabel applies it: spacing from its column norms, the
/// direction the polar factor of its normalised columns (the nearest rotation or reflection),
/// the origin its translation; RAS turned to LPS as ITK does.
/// @throw InputError naming the file: no sform (sform_code 0), or columns farther from
/// orthonormal than kSformOrthonormalTolerance (the message gives the deviation).
SformGeometry sformGeometry(const std::string& path, const NiftiLayout& layout);

}  // namespace vdbmesh::detail
