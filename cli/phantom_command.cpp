#include "phantom_command.h"

#include "vdbmesh/read/image_io.h"
#include "vdbmesh/read/phantom.h"
#include "vdbmesh/read/read_scan.h"
#include "vdbmesh/util/errors.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <memory>

namespace vdbmesh::cli {

namespace {

struct PhantomOptions
{
    std::string shape, output;
    std::vector<int> dims;
    std::vector<double> spacing, origin, direction;
    double radius = 0, length = 0, noise = 0;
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
        writeImage(opt.output, image, !opt.uncompressed);
    }
    if (!opt.quiet) {
        std::cout << "wrote " << opt.output << ": " << opt.shape << ", " << image.dims[0] << "x"
                  << image.dims[1] << "x" << image.dims[2] << " voxels of "
                  << image.geometry.spacing[0] << " x " << image.geometry.spacing[1] << " x "
                  << image.geometry.spacing[2] << " mm\n";
    }
}

}  // namespace

void
addPhantomCommand(CLI::App& app)
{
    auto opt = std::make_shared<PhantomOptions>();
    CLI::App* cmd = app.add_subcommand(
        "phantom", "Write a synthetic CT volume in HU (NIfTI, NRRD, MetaImage, OpenVDB)");
    cmd->add_option("shape", opt->shape, "sphere | cylinder | torus | vertebra | spine")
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
    cmd->add_option(
        "--noise", opt->noise, "Noise SD in HU on trabecular bone (stays above 150 HU)");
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
