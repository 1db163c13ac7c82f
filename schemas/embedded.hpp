// SPDX-License-Identifier: MIT
#pragma once

namespace davn::schemas {

struct EmbeddedSchema {
    const char* name;  // file name without extension, e.g. "trace-v1"
    const char* text;  // the JSON description
};

// Every schemas/*.json compiled into this build, ending with {nullptr, nullptr}.
const EmbeddedSchema* embedded_schemas() noexcept;

} // namespace davn::schemas
