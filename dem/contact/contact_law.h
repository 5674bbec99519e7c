#pragma once
// The contact core in one include: the pair parameters and the contact law (law.h). Kept for
// verify/, whose headers include it.
#include "dem/contact/law.h"
#include "dem/contact/pair_parameters.h"
