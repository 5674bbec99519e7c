#include "app/context.h"

namespace tribo::app {
std::string program_version() { return TRIBO_VERSION; }
}  // namespace tribo::app
