#pragma once
// A fixture for the include-order check: geometry reaching up to render must fail it.
#include "noc/render/scene.hpp"
