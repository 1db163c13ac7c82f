// SPDX-License-Identifier: MIT
// Placeholder so the library target exists before its first source lands.
namespace davn::ingest {}
