#pragma once

namespace groovenet {

// The project's version, reported by the CLI and the WASM module alike.
const char* version();

}  // namespace groovenet
