// vdbmesh: CT scans to finite-element meshes. This file only dispatches subcommands; each
// lives in its own cli/*_command.cpp and calls library stages.
#include "batch_command.h"
#include "fe_run_command.h"
#include "info_command.h"
#include "mesh_command.h"
#include "option_names.h"
#include "phantom_command.h"
#include "quality_command.h"
#include "sweep_command.h"
#include "tables_command.h"

#include "vdbmesh/util/errors.h"

#include "vdbmesh/mesher/mesh_memory_guard.h"
#include "vdbmesh/read/image_io.h"
#include "vdbmesh/util/interruption.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

int
main(int argc, char** argv)
{
    CLI::App app{"vdbmesh " VDBMESH_VERSION
                 ": marching-cubes-smoothed voxel meshes of CT scans for ABAQUS and CalculiX"};
    vdbmesh::installInterruptionHandlers();
    vdbmesh::silenceReaderWarnings();
    app.set_version_flag("--version", "vdbmesh " VDBMESH_VERSION);
    app.require_subcommand(1);
    vdbmesh::cli::addBatchCommand(app);
    vdbmesh::cli::addFeRunCommand(app);
    vdbmesh::cli::addInfoCommand(app);
    vdbmesh::cli::addMeshCommand(app);
    vdbmesh::cli::addPhantomCommand(app);
    vdbmesh::cli::addQualityCommand(app);
    vdbmesh::cli::addSweepCommand(app);
    vdbmesh::cli::addTablesCommand(app);
    // One line on stderr and a documented exit code (include/vdbmesh/util/errors.h).
    auto fail = [](const std::exception& e, int code) {
        std::cerr << "vdbmesh: " << vdbmesh::cli::commandLineMessage(e) << "\n";
        return code;
    };
    try {
        app.parse(argc, argv);
    } catch (const CLI::RuntimeError& e) {
        return e.get_exit_code();
    } catch (const CLI::Error& e) {
        const int rc = app.exit(e);
        return rc == 0 ? 0 : vdbmesh::EXIT_USAGE;
    } catch (const vdbmesh::InputError& e) {
        return fail(e, vdbmesh::EXIT_INPUT);
    } catch (const vdbmesh::OutputError& e) {
        return fail(e, vdbmesh::EXIT_OUTPUT);
    } catch (const vdbmesh::EmptyMeshError& e) {
        return fail(e, vdbmesh::EXIT_EMPTY_MESH);
    } catch (const vdbmesh::BadElementsError& e) {
        return fail(e, vdbmesh::EXIT_BAD_ELEMENTS);
    } catch (const vdbmesh::MemoryLimitError& e) {
        return fail(e, vdbmesh::EXIT_MEMORY);
    } catch (const vdbmesh::JobsFailedError& e) {
        return fail(e, vdbmesh::EXIT_JOBS_FAILED);
    } catch (const std::invalid_argument& e) {
        return fail(e, vdbmesh::EXIT_USAGE);
    } catch (const std::bad_alloc& e) {
        return fail(e, vdbmesh::EXIT_INTERNAL);
    } catch (const std::exception& e) {
        return fail(e, vdbmesh::EXIT_INTERNAL);
    }
    return 0;
}
