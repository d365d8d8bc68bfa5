#pragma once
// Off-screen field pictures. Filled in by the renderer work; the library exists so that the
// dependency rule (render meets the others only in lcmtypes and domain) holds from day one.
#include <string>

namespace rcll::render {
/// Library version string, for --version output.
const char* version();
}
