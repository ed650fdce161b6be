#include "info_command.h"

#include "vdbmesh/read/dicom_series.h"
#include "vdbmesh/read/hounsfield.h"
#include "vdbmesh/read/image_stats.h"
#include "vdbmesh/read/read_scan.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <memory>

namespace vdbmesh::cli {

namespace {

struct InfoOptions
{
    std::string input, series;
};

void
printGeometry(const DenseImage& image)
{
    const auto& g = image.geometry;
    std::cout << "dims        " << image.dims[0] << " x " << image.dims[1] << " x " << image.dims[2]
              << "\n"
              << "spacing     " << g.spacing[0] << " x " << g.spacing[1] << " x " << g.spacing[2]
              << " mm\n"
              << "origin      " << g.origin[0] << ", " << g.origin[1] << ", " << g.origin[2]
              << " mm (LPS)\n"
              << "direction   " << g.direction[0] << " " << g.direction[1] << " " << g.direction[2]
              << " | " << g.direction[3] << " " << g.direction[4] << " " << g.direction[5] << " | "
              << g.direction[6] << " " << g.direction[7] << " " << g.direction[8]
              << "  (axes point " << axisCodes(g) << ")\n";
}

void
runInfo(const InfoOptions& opt)
{
    std::error_code ec;
    if (std::filesystem::is_directory(opt.input, ec) && opt.series.empty()) {
        const auto series = listDicomSeries(opt.input);
        std::cout << opt.input << ": " << series.size()
                  << " DICOM series (the largest is read by default)\n";
        for (std::size_t i = 0; i < series.size(); ++i) {
            const auto& s = series[i];
            ScanGeometry g;
            g.direction = s.direction;
            std::cout << "  " << i + 1 << ": UID " << (s.uid.empty() ? "(empty)" : s.uid) << "  \""
                      << s.description << "\"  " << s.files.size() << " slices of " << s.columns
                      << " x " << s.rows << ", spacing " << s.pixelSpacing[0] << " x "
                      << s.pixelSpacing[1] << " x ";
            if (s.sliceSpacing > 0) {
                std::cout << s.sliceSpacing;
            } else {
                std::cout << "uneven";
            }
            std::cout << " mm, axes point " << axisCodes(g) << "\n";
        }
        return;
    }
    ReadOptions load;
    load.seriesUid = opt.series;
    std::string what;
    if (isVdbPath(opt.input)) {
        const Scan scan = readScan(opt.input, load, &what);
        const auto d = scan.indexBox.dim();
        DenseImage shape;
        shape.dims = {d.x(), d.y(), d.z()};
        shape.geometry = scan.geometry;
        std::cout << opt.input << " (" << what << " '" << scan.grid->getName() << "', index box "
                  << scan.indexBox << ")\n";
        printGeometry(shape);
        float lo = scan.grid->background(), hi = lo;
        for (auto it = scan.grid->tree().cbeginValueAll(); it; ++it) {
            lo = std::min(lo, *it);
            hi = std::max(hi, *it);
        }
        std::cout << "values      " << lo << " .. " << hi << " (background "
                  << scan.grid->background() << ")\n";
        return;
    }
    const DenseImage image = readInputImage(opt.input, load, &what);
    std::cout << opt.input << " (" << what << ")\n";
    printGeometry(image);
    const ImageStats stats = computeImageStats(image);
    std::cout << "values      " << stats.minimum << " .. " << stats.maximum << ", mean "
              << stats.mean << "\n"
              << "histogram  ";
    const double width = (double(stats.maximum) - stats.minimum) / double(stats.histogram.size());
    for (std::size_t b = 0; b < stats.histogram.size(); ++b) {
        std::cout << (b ? ", " : " ") << "[" << stats.minimum + b * width << ") "
                  << stats.histogram[b];
    }
    std::cout << "\nsuggested   --iso " << stats.suggestedBoneIso
              << " (Otsu over values above -200)\n";
    const HounsfieldVerdict hu = classifyHounsfield(image.values);
    std::cout << "units       " << (hu.hounsfield ? "HU: " : "not HU: ") << hu.reason
              << (hu.hounsfield ? "" : " (--bone-materials needs --density)") << "\n";
}

}  // namespace

void
addInfoCommand(CLI::App& app)
{
    auto opt = std::make_shared<InfoOptions>();
    CLI::App* cmd =
        app.add_subcommand("info", "Describe a scan, or list the DICOM series of a directory");
    cmd->add_option("input", opt->input, "Scan file or DICOM directory")->required();
    cmd->add_option(
        "--series", opt->series, "DICOM: describe this series (UID or number in the list)");
    cmd->callback([opt]() { runInfo(*opt); });
}

}  // namespace vdbmesh::cli
