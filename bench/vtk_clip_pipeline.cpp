// The reference pipeline of issue 9, timed in the same run as vdbmesh (scripts/bench.sh):
// VTK's NIfTI reader -> vtkTableBasedClipDataSet (value = iso, InsideOut off: keeps the values
// above iso, the bone) -> vtkXMLUnstructuredGridWriter (binary, appended, uncompressed).
// Built only with -DVDBMESH_BENCH_VTK=ON (Debian's libvtk9-dev); never a vdbmesh dependency.
// Usage: vtk_clip_pipeline INPUT.nii ISO OUTPUT.vtu   prints one line of key=value figures.
#include <vtkNIFTIImageReader.h>
#include <vtkNew.h>
#include <vtkTableBasedClipDataSet.h>
#include <vtkUnstructuredGrid.h>
#include <vtkXMLUnstructuredGridWriter.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

namespace {

double
secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int
main(int argc, char** argv)
{
    if (argc != 4) {
        std::fprintf(stderr, "usage: %s INPUT.nii ISO OUTPUT.vtu\n", argv[0]);
        return 2;
    }
    const auto start = std::chrono::steady_clock::now();
    vtkNew<vtkNIFTIImageReader> reader;
    reader->SetFileName(argv[1]);
    reader->Update();
    const double read = secondsSince(start);

    const auto clipStart = std::chrono::steady_clock::now();
    vtkNew<vtkTableBasedClipDataSet> clip;
    clip->SetInputConnection(reader->GetOutputPort());
    clip->SetValue(std::atof(argv[2]));
    clip->SetInsideOut(false);
    clip->Update();
    const double clipSeconds = secondsSince(clipStart);

    const auto writeStart = std::chrono::steady_clock::now();
    vtkNew<vtkXMLUnstructuredGridWriter> writer;
    writer->SetInputConnection(clip->GetOutputPort());
    writer->SetFileName(argv[3]);
    writer->SetDataModeToAppended();
    writer->EncodeAppendedDataOff();
    writer->SetCompressorTypeToNone();
    if (!writer->Write()) {
        std::fprintf(stderr, "%s: could not write\n", argv[3]);
        return 1;
    }
    const double write = secondsSince(writeStart);
    std::printf("cells=%lld points=%lld read_s=%.3f clip_s=%.3f write_s=%.3f total_s=%.3f\n",
        static_cast<long long>(clip->GetOutput()->GetNumberOfCells()),
        static_cast<long long>(clip->GetOutput()->GetNumberOfPoints()), read, clipSeconds, write,
        secondsSince(start));
    return 0;
}
