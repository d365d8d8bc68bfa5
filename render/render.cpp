#include "render/render.h"

namespace rcll::render {
const char* version() { return "0.1"; }
}
