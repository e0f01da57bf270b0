// The raster kernels built for x86-64-v3 (AVX2): the 8-lane vectors map to single ymm
// registers. Chosen at run time by raster.cpp when the processor supports it.
#include "raster.h"

#pragma GCC diagnostic ignored "-Wpsabi"

#define SKYLIT_RASTER_NS avx2
#include "raster_kernels.inl"
