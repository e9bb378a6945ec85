// The precision names (real.glsl) for float; no include guard: a robust kernel switches back to
// them after its primary rays' functions in double (primary_hit.glsl).
#include "real_undef.glsl"
#define REAL float
#define VEC3 vec3
#define REAL_ROUNDOFF 5.9604644775390625e-8  // 2^-24: half the gap between 1 and the next float
#define REAL_MAX RT_FLOAT_MAX
#define SPHERE_T GpuSphere
#define MATERIAL_T GpuMaterial
#define LIGHT_T GpuLight
#define SAMPLE_SUM_T GpuSampleSum
