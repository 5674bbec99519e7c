#include "study/core/context.h"

namespace tribo::study {

using namespace tribo::io;  // result folders, interruption, progress
std::string program_version() { return TRIBO_VERSION; }
}  // namespace tribo::study
