#include "dem/engine/lane_path.h"

namespace tribo::engine {

namespace {

#if defined(__x86_64__) || defined(__i386__)
bool has_avx2() { return __builtin_cpu_supports("avx2"); }
bool has_avx512f() { return __builtin_cpu_supports("avx512f"); }
bool has_avx512vl() { return __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl"); }
#else
bool has_avx2() { return false; }
bool has_avx512f() { return false; }
bool has_avx512vl() { return false; }
#endif

}  // namespace

int lane_count(LanePath path) {
    switch (path) {
        case LanePath::sse2_2: return 2;
        case LanePath::avx2_4:
        case LanePath::avx512vl_4: return 4;
        case LanePath::avx512_8: return 8;
    }
    return 2;
}

std::string_view lane_path_name(LanePath path) {
    switch (path) {
        case LanePath::sse2_2: return "SSE2";
        case LanePath::avx2_4: return "AVX2";
        case LanePath::avx512vl_4: return "AVX2 in AVX-512VL's 32 registers";
        case LanePath::avx512_8: return "AVX-512";
    }
    return "?";
}

bool lane_path_supported(LanePath path) {
    switch (path) {
        case LanePath::sse2_2: return true;
        case LanePath::avx2_4: return has_avx2();
        case LanePath::avx512vl_4: return has_avx2() && has_avx512vl();
        case LanePath::avx512_8: return has_avx512f();
    }
    return false;
}

LanePath lane_path(int requested) {
    if (requested == 2 || !lane_path_supported(LanePath::avx2_4)) return LanePath::sse2_2;
    if (requested == 8 && lane_path_supported(LanePath::avx512_8)) return LanePath::avx512_8;
    if (requested == 4) return LanePath::avx2_4;
    return lane_path_supported(LanePath::avx512vl_4) ? LanePath::avx512vl_4 : LanePath::avx2_4;
}

}  // namespace tribo::engine
