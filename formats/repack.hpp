// SPDX-License-Identifier: MIT
#pragma once

// Repacking: a file again, compressed. Built on the HDF5 layer's public API
// (formats/h5.hpp).

#include <filesystem>

namespace davn::formats::h5 {

// Copies the file at `from` to a new file `to` with every dataset chunked
// (about 1 MiB per chunk), shuffled, deflated at `gzip_level` and
// checksummed (Fletcher32): the same groups, datasets, types, shapes,
// values and attributes, so the same content hash, in less space. A file
// with dimension scales is refused (traces have none), and so is one with
// a dataset or attribute of a type h5::Type does not name.
void repack(const std::filesystem::path& from, const std::filesystem::path& to, int gzip_level);

} // namespace davn::formats::h5
