// The baseline (x86-64, SSE2) build of the raster kernels, and the dispatcher that picks
// the AVX2 build when the processor has it. Both builds run the same IEEE operations per
// lane, so they produce the same image bit for bit (a test holds that); AVX2 is only faster.
#include <cstdlib>
#include <cstring>

#include "raster.h"

// The 8-lane vector types are internal to these kernels; GCC's ABI note does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#define SKYLIT_RASTER_NS baseline
#include "raster_kernels.inl"

namespace skylit::render::detail {

#if defined(SKYLIT_HAVE_AVX2_KERNELS)
namespace avx2 {
std::uint64_t rasterTriangleKernel(const PostVertex* const v[3], const float* const a[3], const ObjectShading& sh,
                                   std::uint32_t flatColour, Interp interp, const TileRect& rect,
                                   const RasterTarget& rt);
}
#endif

using Kernel = std::uint64_t (*)(const PostVertex* const[3], const float* const[3], const ObjectShading&, std::uint32_t,
                                 Interp, const TileRect&, const RasterTarget&);

static Kernel chooseKernel() {
    const char* force = std::getenv("SKYLIT_RASTER");
    (void)force;
#if defined(SKYLIT_HAVE_AVX2_KERNELS)
    const bool wantBaseline = force && std::strcmp(force, "baseline") == 0;
    if (!wantBaseline && __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
        __builtin_cpu_supports("bmi2")) {
        return avx2::rasterTriangleKernel;
    }
#endif
    return baseline::rasterTriangleKernel;
}

static Kernel& activeKernel() {
    static Kernel k = chooseKernel();
    return k;
}

std::string_view rasterKernelName() {
#if defined(SKYLIT_HAVE_AVX2_KERNELS)
    if (activeKernel() == avx2::rasterTriangleKernel) return "avx2";
#endif
    return "baseline";
}

std::uint64_t rasterTriangle(const PostVertex* const v[3], const float* const a[3], const ObjectShading& sh,
                             std::uint32_t flatColour, Interp interp, const TileRect& rect, const RasterTarget& rt) {
    return activeKernel()(v, a, sh, flatColour, interp, rect, rt);
}

}  // namespace skylit::render::detail
