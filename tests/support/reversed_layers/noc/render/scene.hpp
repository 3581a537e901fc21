#pragma once
// A fixture for the include-order check (see ../geometry/shape.hpp).
#include "noc/geometry/shape.hpp"
