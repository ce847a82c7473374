#pragma once
// Moved to mps/core/ (transitional forwarding header; to be removed).
#include "mps/core/scheme_constants.hpp"
