#include "tables_command.h"

#include "vdbmesh/tables/cell_table_generator.h"
#include "vdbmesh/util/whole_file.h"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <stdexcept>

namespace vdbmesh::cli {

namespace {

struct TablesOptions
{
    std::string writePath;
    std::string checkPath;
};

// Writes to a temporary name and renames, so a failed write leaves no partial file.
void
writeWholeFile(const std::string& path, const std::string& text)
{
    const std::string tmp = path + ".tmp";
    {
        std::ofstream out(tmp, std::ios::binary);
        out << text;
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw std::runtime_error(path + ": write failed");
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw std::runtime_error(path + ": cannot rename " + tmp + " into place");
    }
}

void
printSummary(const GeneratedCellTable& hexTet, const GeneratedCellTable& pyramid)
{
    std::cout << "hex-tet:          " << hexTet.totalTets << " tets over 256 cases, at most "
              << hexTet.maxElementsPerCase << " per case (" << hexTet.searchedCases
              << " cases by search; the paper: 1632 tets, at most 10)\n"
              << "hex-pyramid-tet:  " << pyramid.totalTets << " tets + " << pyramid.totalPyramids
              << " pyramids, at most " << pyramid.maxElementsPerCase << " per case ("
              << pyramid.centreConedCases << " cases coned from the cell centre)\n";
}

int
runTables(const TablesOptions& opt)
{
    const GeneratedCellTable hexTet = generateCellTable(CellTableMode::HEX_TET);
    const GeneratedCellTable pyramid = generateCellTable(CellTableMode::HEX_PYRAMID_TET);
    printSummary(hexTet, pyramid);
    const std::string source = renderCellTablesSource(hexTet, pyramid, kCellTablesCommand);
    if (!opt.writePath.empty()) {
        writeWholeFile(opt.writePath, source);
        std::cout << "wrote " << opt.writePath << "\n";
    }
    if (!opt.checkPath.empty()) {
        if (readWholeFile(opt.checkPath) != source) {
            std::cerr << "vdbmesh tables: " << opt.checkPath
                      << " differs from the generated tables; run `" << kCellTablesCommand << "`\n";
            return 1;
        }
        std::cout << opt.checkPath << " matches the generated tables\n";
    }
    return 0;
}

}  // namespace

void
addTablesCommand(CLI::App& app)
{
    auto opt = std::make_shared<TablesOptions>();
    CLI::App* cmd = app.add_subcommand(
        "tables", "Generate the cut-cell element tables from the rules and print their statistics");
    cmd->add_option("--write", opt->writePath, "Write the tables as C++ source to FILE")
        ->type_name("FILE");
    cmd->add_option("--check", opt->checkPath,
           "Fail unless FILE equals the generated tables (e.g. src/mesher/cell_tables.inc)")
        ->type_name("FILE");
    cmd->callback([opt]() {
        const int rc = runTables(*opt);
        if (rc != 0) throw CLI::RuntimeError(rc);
    });
}

}  // namespace vdbmesh::cli
