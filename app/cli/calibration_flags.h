#pragma once
// Flags and messages shared by the commands that read or write calibrations.
#include <CLI/CLI.hpp>

#include <string>

#include "core/io/slicer_scene.h"

namespace uscal::cli {

// --slicer-scene plus|ras (default plus): the convention of written ITK transform files
// (core/io/slicer_scene.h).
void AddSlicerSceneOption(CLI::App* command, std::string* scene);
SlicerScene SlicerSceneFromFlag(const std::string& scene);

// "warning: <line>" on stderr; nothing for an empty line.
void PrintStraighteningWarning(const std::string& line);

}  // namespace uscal::cli
