// A top layer (the C API) including another (the command line): check_layers.cmake must refuse it.
#include "noc/capi/noc_c.h"
#include "noc/cli/args.hpp"
