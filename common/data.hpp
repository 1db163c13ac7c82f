// SPDX-License-Identifier: MIT
#pragma once

#include <filesystem>

// davn's data folder: the ring scenario, configs, schemas and workflow that
// the binary reads at run time, found without the source tree.
namespace davn {

// The folder holding scenarios/ring: $DAVN_DATA_DIR when set; otherwise
// PREFIX/share/davn for an installed PREFIX/bin/davn; otherwise share/davn
// beside the binary (the build tree). davn::Error naming the variable when
// it points elsewhere, or the places tried when none holds the data.
std::filesystem::path data_dir();

} // namespace davn
