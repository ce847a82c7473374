#pragma once
// Moved to mps/core/ (transitional forwarding header; to be removed).
#include "mps/core/params.hpp"
