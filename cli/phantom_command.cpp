#include "phantom_command.h"

#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/read_scan.h"
#include "vdbmesh/util/errors.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>
#include <optional>

namespace vdbmesh::cli {

namespace {

struct PhantomOptions
{
    std::string shape, output;
    std::vector<int> dims;
    std::vector<double> spacing, origin, direction;
    double radius = 0, length = 0, noise = 0;
    std::optional<double> boneFraction, cellSize;
    std::string voxelType = "float";
    std::uint64_t seed = 1;
    bool quiet = false;
    bool uncompressed = false;
};

template<std::size_t N, typename T>
std::array<T, N>
toArray(const std::vector<T>& v)
{
    std::array<T, N> a{};
    for (std::size_t i = 0; i < N; ++i) a[i] = v[i];
    return a;
}

void
runPhantom(const PhantomOptions& opt)
{
    PhantomParams p;
    p.shape = parsePhantomShape(opt.shape);
    if (!opt.dims.empty()) p.dims = toArray<3>(opt.dims);
    if (!opt.spacing.empty()) p.spacing = toArray<3>(opt.spacing);
    if (!opt.origin.empty()) p.origin = toArray<3>(opt.origin);
    if (!opt.direction.empty()) p.direction = toArray<9>(opt.direction);
    if (opt.radius > 0) p.radius = opt.radius;
    if (opt.length > 0) p.length = opt.length;
    p.noise = opt.noise;
    p.seed = opt.seed;
    p.boneFraction = opt.boneFraction;
    p.cellSize = opt.cellSize;
    p.voxelType = parseVoxelType(opt.voxelType);
    if (p.voxelType != VoxelType::FLOAT32 && isVdbPath(opt.output)) {
        throw UsageError("--type " + opt.voxelType +
            ": an OpenVDB output holds float voxels; write .nii, .nrrd or .mha instead");
    }
    if (opt.uncompressed && !compressionIsChosen(opt.output)) {
        throw UsageError(
            "--uncompressed: only .mha, .mhd, .nrrd and .nhdr outputs store their voxels "
            "either way, not " +
            opt.output);
    }
    const DenseImage image = makePhantom(p);
    if (isVdbPath(opt.output)) {
        writeVdb(opt.output, denseToScan(image));
    } else {
        writeImage(opt.output, image, !opt.uncompressed, p.voxelType);
    }
    if (!opt.quiet) {
        std::cout << "wrote " << opt.output << ": " << opt.shape << ", " << image.dims[0] << "x"
                  << image.dims[1] << "x" << image.dims[2] << " " << voxelTypeName(p.voxelType)
                  << " voxels of " << image.geometry.spacing[0] << " x "
                  << image.geometry.spacing[1] << " x " << image.geometry.spacing[2] << " mm";
        if (p.shape == PhantomShape::TRABECULAR) {
            std::cout << "; bone fraction " << p.boneFraction.value_or(0.2) << " above --iso "
                      << trabecularMiddleGrey(p.voxelType);
        }
        std::cout << "\n";
    }
}

}  // namespace

void
addPhantomCommand(CLI::App& app)
{
    auto opt = std::make_shared<PhantomOptions>();
    CLI::App* cmd = app.add_subcommand(
        "phantom", "Write a synthetic CT volume in HU (NIfTI, NRRD, MetaImage, OpenVDB)");
    cmd->add_option(
           "shape", opt->shape, "sphere | cylinder | torus | vertebra | spine | trabecular")
        ->required();
    cmd->add_option(
           "-o,--output", opt->output, "Image file: .nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd, .vdb")
        ->required();
    cmd->add_option("--dims", opt->dims, "Voxels X,Y,Z (default 96,96,64)")
        ->delimiter(',')
        ->expected(3);
    cmd->add_option(
           "--spacing", opt->spacing, "Voxel size X,Y,Z in mm (default: field of view / dims)")
        ->delimiter(',')
        ->expected(3);
    cmd->add_option("--radius", opt->radius, "Sphere/cylinder/torus-tube radius, mm");
    cmd->add_option("--length", opt->length, "Cylinder length, mm");
    cmd->add_option("--noise", opt->noise,
        "Noise SD in HU on trabecular bone (stays above 150 HU); trabecular: on every voxel, "
        "never across the middle grey value");
    cmd->add_option("--bone-fraction", opt->boneFraction,
        "trabecular: share of the voxels that are bone, 0.02..0.6 (default 0.2)");
    cmd->add_option("--cell-size", opt->cellSize,
        "trabecular: mean pore spacing in mm, the plates and rods around it (default 0.8)");
    cmd->add_option("--type", opt->voxelType,
        "Voxel type stored: float | int16 | uint8 (uint8 only for trabecular; default float)");
    cmd->add_option("--seed", opt->seed, "Noise seed");
    cmd->add_option(
           "--origin", opt->origin, "World position of voxel 0,0,0 in mm (default: centred)")
        ->delimiter(',')
        ->expected(3);
    cmd->add_option("--direction", opt->direction, "Direction matrix, 9 values row-major (ITK)")
        ->delimiter(',')
        ->expected(9);
    cmd->add_flag("--uncompressed", opt->uncompressed,
        "Store the voxels uncompressed (.mha, .mhd, .nrrd, .nhdr; default: zlib or gzip)");
    cmd->add_flag("-q,--quiet", opt->quiet, "Print nothing on success");
    cmd->callback([opt]() { runPhantom(*opt); });
}

}  // namespace vdbmesh::cli
