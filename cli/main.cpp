// vdbmesh: CT scans to finite-element meshes. This file only dispatches subcommands; each
// lives in its own cli/*_command.cpp and calls library stages.
#include "mesh_command.h"
#include "phantom_command.h"
#include "tables_command.h"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

int
main(int argc, char** argv)
{
    CLI::App app{"vdbmesh " VDBMESH_VERSION
                 ": marching-cubes-smoothed voxel meshes of CT scans for ABAQUS and CalculiX"};
    app.set_version_flag("--version", "vdbmesh " VDBMESH_VERSION);
    app.require_subcommand(1);
    vdbmesh::cli::addMeshCommand(app);
    vdbmesh::cli::addPhantomCommand(app);
    vdbmesh::cli::addTablesCommand(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::Error& e) {
        return app.exit(e);
    } catch (const std::exception& e) {
        std::cerr << "vdbmesh: " << e.what() << "\n";
        return 1;
    }
    return 0;
}
